#include "foothold/learning/sample_set.hpp"

#include <array>
#include <cmath>
#include <optional>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr std::array<CoefficientId, kCoefficientCount> kAllInputs = {
    CoefficientId::kK1, CoefficientId::kK2, CoefficientId::kK3, CoefficientId::kK4};
constexpr std::string_view kSlipColumn = "slip";

void setInput(TerrainCoefficients& k, CoefficientId input, double value) noexcept {
  switch (input) {
    case CoefficientId::kK1:
      k.k1 = value;
      break;
    case CoefficientId::kK2:
      k.k2 = value;
      break;
    case CoefficientId::kK3:
      k.k3 = value;
      break;
    case CoefficientId::kK4:
      k.k4 = value;
      break;
  }
}

}  // namespace

SampleSet sampleSetFromTable(const CsvTable& table,
                             const std::vector<CoefficientId>& required_inputs) {
  // Columns of the four coefficients; a required one must be present.
  std::array<std::optional<std::size_t>, kCoefficientCount> k_column;
  std::array<bool, kCoefficientCount> required{};
  for (const CoefficientId input : required_inputs) {
    required[static_cast<std::size_t>(input)] = true;
  }
  for (const CoefficientId input : kAllInputs) {
    const auto i = static_cast<std::size_t>(input);
    k_column[i] = required[i] ? std::optional(table.requireColumn(inputName(input)))
                              : table.findColumn(inputName(input));
  }
  const std::size_t slip_column = table.requireColumn(kSlipColumn);

  SampleSet set;
  std::vector<std::size_t> label_columns;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    bool is_data = c == slip_column;
    for (const auto& kc : k_column)
      is_data = is_data || (kc && *kc == c);
    if (!is_data) {
      label_columns.push_back(c);
      set.label_names.push_back(table.header[c]);
    }
  }

  const double nan = std::nan("");
  set.samples.reserve(table.rows.size());
  set.labels.reserve(table.rows.size() * label_columns.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    Sample sample;
    for (const CoefficientId input : kAllInputs) {
      const auto i = static_cast<std::size_t>(input);
      double value = nan;
      if (k_column[i]) {
        value = table.number(r, *k_column[i]);
        if (required[i] && !std::isfinite(value)) {
          throw InputError(table.where(r) + ": input " + std::string(inputName(input)) + " is " +
                           table.rows[r][*k_column[i]] + "; every used input must be finite");
        }
      }
      setInput(sample.k, input, value);
    }
    sample.slip = table.number(r, slip_column);
    if (!std::isfinite(sample.slip)) {
      throw InputError(table.where(r) + ": slip is " + table.rows[r][slip_column] +
                       "; it must be finite");
    }
    set.samples.push_back(sample);
    for (const std::size_t c : label_columns)
      set.labels.push_back(table.rows[r][c]);
  }
  if (set.samples.empty()) throw InputError(table.source + ": no samples (only a header)");
  return set;
}

SampleSet loadSampleSet(const std::filesystem::path& path,
                        const std::vector<CoefficientId>& required_inputs) {
  return sampleSetFromTable(readCsvTable(path), required_inputs);
}

void saveSampleSet(const SampleSet& samples, const std::filesystem::path& path) {
  const std::size_t label_count = samples.label_names.size();
  if (samples.labels.size() != samples.samples.size() * label_count) {
    throw InputError("sample set for " + path.string() + ": " +
                     std::to_string(samples.labels.size()) + " descriptive fields for " +
                     std::to_string(samples.samples.size()) + " samples and " +
                     std::to_string(label_count) + " descriptive columns");
  }
  CsvTable table;
  table.header = {"K1", "K2", "K3", "K4", std::string(kSlipColumn)};
  table.header.insert(table.header.end(), samples.label_names.begin(), samples.label_names.end());
  table.rows.reserve(samples.samples.size());
  for (std::size_t s = 0; s < samples.samples.size(); ++s) {
    const Sample& sample = samples.samples[s];
    std::vector<std::string> row = {formatNumber(sample.k.k1), formatNumber(sample.k.k2),
                                    formatNumber(sample.k.k3), formatNumber(sample.k.k4),
                                    formatNumber(sample.slip)};
    for (std::size_t c = 0; c < label_count; ++c) {
      const std::string& label = samples.labels[s * label_count + c];
      if (label.find_first_of(",\n\r") != std::string::npos) {
        throw InputError("sample " + std::to_string(s) + ", column '" + samples.label_names[c] +
                         "': descriptive field '" + label + "' contains a comma or line break");
      }
      row.push_back(label);
    }
    table.rows.push_back(std::move(row));
  }
  writeCsvTable(table, path);
}

}  // namespace foothold
