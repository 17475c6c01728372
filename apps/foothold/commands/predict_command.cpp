// `foothold predict`: evaluate a decision surface on every row of a CSV file
// and write the rows back with the prediction P and an in_bounds flag
// (docs/learning.md).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/learning/decision_surface.hpp"

namespace foothold::cli {
namespace {

struct PredictOptions {
  std::string surface;
  std::string samples;
  std::string out;
};

constexpr std::string_view kPredictionColumn = "P";
constexpr std::string_view kInBoundsColumn = "in_bounds";

void runPredict(const PredictOptions& o) {
  const DecisionSurface surface = DecisionSurface::load(o.surface);
  const CsvTable in = readCsvTable(o.samples);
  std::vector<std::size_t> input_columns;
  for (const CoefficientId input : surface.inputs()) {
    input_columns.push_back(in.requireColumn(inputName(input)));
  }

  // Earlier P / in_bounds columns (a file that was predicted before) are replaced.
  CsvTable out;
  std::vector<std::size_t> kept;
  for (std::size_t c = 0; c < in.header.size(); ++c) {
    if (in.header[c] != kPredictionColumn && in.header[c] != kInBoundsColumn) {
      kept.push_back(c);
      out.header.push_back(in.header[c]);
    }
  }
  out.header.emplace_back(kPredictionColumn);
  out.header.emplace_back(kInBoundsColumn);

  std::vector<double> x(input_columns.size());
  std::size_t inside = 0;
  std::size_t unknown = 0;
  out.rows.reserve(in.rows.size());
  for (std::size_t r = 0; r < in.rows.size(); ++r) {
    for (std::size_t i = 0; i < input_columns.size(); ++i)
      x[i] = in.number(r, input_columns[i]);
    const double p = surface.evaluate(std::span<const double>(x));
    const bool in_bounds = surface.inBounds(std::span<const double>(x));
    inside += in_bounds ? 1 : 0;
    unknown += std::isnan(p) ? 1 : 0;
    std::vector<std::string> row;
    row.reserve(out.header.size());
    for (const std::size_t c : kept)
      row.push_back(in.rows[r][c]);
    row.push_back(formatNumber(p));
    row.emplace_back(in_bounds ? "1" : "0");
    out.rows.push_back(std::move(row));
  }
  writeCsvTable(out, o.out);
  std::cout << fmt::format(
      "predicted {} rows with a degree-{} surface in {}: {} inside the training bounds, {} "
      "outside{} -> {}\n",
      in.rows.size(), surface.degree(), formatInputList(surface.inputs()), inside,
      in.rows.size() - inside,
      unknown ? fmt::format(" ({} with an unknown input, P = nan)", unknown) : std::string(),
      o.out);
}

}  // namespace

void addPredictCommand(CLI::App& app) {
  auto options = std::make_shared<PredictOptions>();
  CLI::App* sub = app.add_subcommand(
      "predict",
      "Evaluate a decision surface on every row of a CSV file. The columns named by the "
      "surface's inputs (e.g. K1,K2,K3) are read; all columns are copied through and P "
      "(predicted slip) and in_bounds (1 inside the training bounds, else 0) are appended. "
      "See docs/learning.md.");
  sub->add_option("--surface", options->surface, "Decision surface (.json from `learn`).")
      ->required();
  sub->add_option("--samples", options->samples, "Input CSV with a header.")->required();
  sub->add_option("--out", options->out, "Output CSV.")->required();
  sub->callback([options] { runPredict(*options); });
}

}  // namespace foothold::cli
