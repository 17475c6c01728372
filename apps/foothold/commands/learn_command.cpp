// `foothold learn`: discretise a slip sample file, fit a decision surface and
// save it as JSON; prints the fit statistics (docs/learning.md).
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/learning/sample_set.hpp"

namespace foothold::cli {
namespace {

struct LearnOptions {
  std::string samples;
  std::string inputs;
  int bins = DiscretiserParams{}.bins_per_axis;
  int degree = FitOptions{}.degree;
  std::string solver = "qr";
  std::string clamp = "training-range";
  std::string out;
};

std::string unitOf(TerrainInput input) {
  return input == TerrainInput::kK3 ? "rad" : "m";
}

void runLearn(const LearnOptions& o) {
  const std::vector<TerrainInput> inputs = parseInputList(o.inputs);
  FitOptions fit;
  fit.degree = o.degree;
  if (o.solver == "qr") {
    fit.solver = LeastSquaresSolver::kColumnPivotingQr;
  } else if (o.solver == "svd") {
    fit.solver = LeastSquaresSolver::kSvd;
  } else {
    throw InputError("--solver: '" + o.solver + "' is not one of qr, svd");
  }
  if (o.clamp == "training-range") {
    fit.clamp_to_training_range = true;
  } else if (o.clamp == "none") {
    fit.clamp_to_training_range = false;
  } else {
    throw InputError("--clamp: '" + o.clamp + "' is not one of training-range, none");
  }
  fit.validate();
  DiscretiserParams bins;
  bins.bins_per_axis = o.bins;
  bins.validate();

  const SampleSet samples = loadSampleSet(o.samples, inputs);
  const TrainingPoints points = discretiseSamples(samples, inputs, bins);
  const DecisionSurface surface = DecisionSurface::fit(points, fit);
  surface.save(o.out);

  const FitStatistics& s = surface.statistics();
  std::string bounds;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    bounds += fmt::format("{}{} [{:.6g}, {:.6g}] {}", i ? ", " : "", inputName(inputs[i]),
                          surface.lowerBounds()[static_cast<Eigen::Index>(i)],
                          surface.upperBounds()[static_cast<Eigen::Index>(i)], unitOf(inputs[i]));
  }
  std::cout << fmt::format(
      "decision surface: degree {} in {} from {} samples\n"
      "  bins per axis     {} ({} non-empty)\n"
      "  training points   {}\n"
      "  terms             {}\n"
      "  rank              {}\n"
      "  rms residual      {:.6g}\n"
      "  max |residual|    {:.6g}\n"
      "  condition number  {:.6g}\n"
      "  training bounds   {}\n"
      "  predictions       {}\n"
      "wrote {}\n",
      fit.degree, formatInputList(inputs), samples.size(), bins.bins_per_axis, points.size(),
      s.points, s.terms, s.rank, s.rms_residual, s.max_abs_residual, s.condition_number, bounds,
      surface.clampsPredictions()
          ? fmt::format("clamped to the training slip range [{:.6g}, {:.6g}]",
                        surface.predictionLower(), surface.predictionUpper())
          : std::string("not clamped (the bare polynomial)"),
      o.out);
}

}  // namespace

void addLearnCommand(CLI::App& app) {
  auto options = std::make_shared<LearnOptions>();
  CLI::App* sub = app.add_subcommand(
      "learn",
      "Fit a decision surface (predicted slip as a polynomial in chosen terrain coefficients) "
      "to a slip sample file: bin the samples on a regular grid, fit the bin means by least "
      "squares, save the surface as JSON and print the fit statistics. See docs/learning.md.");
  sub->add_option("--samples", options->samples,
                  "Sample file: CSV with header K1,K2,K3,K4,slip (+ descriptive columns).")
      ->required();
  sub->add_option("--inputs", options->inputs,
                  "Comma-separated inputs of the polynomial, any of K1..K4, e.g. K1,K2,K3.")
      ->required();
  sub->add_option("--bins", options->bins, "Bins per input axis (default 10).");
  sub->add_option("--degree", options->degree, "Total degree of the polynomial (default 3).");
  sub->add_option("--solver", options->solver,
                  "Least-squares solver: qr (column-pivoting QR, default) or svd.");
  sub->add_option("--clamp", options->clamp,
                  "Prediction clamp: training-range (default: P is limited to the smallest and "
                  "largest training-point slip) or none (the bare polynomial).");
  sub->add_option("--out", options->out, "Output decision surface (.json).")->required();
  sub->callback([options] { runLearn(*options); });
}

}  // namespace foothold::cli
