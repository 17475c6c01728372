// `foothold learn`: discretise a slip sample file, fit a decision surface and
// save it as JSON; measures the surface's out-of-sample quality by grouped
// k-fold cross-validation and, unless they are given, chooses the degree, the
// bins and the ridge penalty by it; prints the fit and the validation
// (docs/learning.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/learning/cross_validation.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/learning/hyperparameter_search.hpp"
#include "foothold/learning/sample_set.hpp"

namespace foothold::cli {
namespace {

// Rows of the candidate table printed after a search.
constexpr std::size_t kTableRows = 10;

struct LearnOptions {
  std::string samples;
  std::string inputs;
  int bins = DiscretiserParams{}.bins_per_axis;
  int degree = FitOptions{}.degree;
  double ridge = FitOptions{}.ridge_lambda;
  std::string solver = "qr";
  std::string clamp = "training-range";
  int folds = CrossValidationOptions{}.folds;
  std::string group_by = CrossValidationOptions{}.group_by;
  std::uint64_t cv_seed = kDefaultCrossValidationSeed;
  std::string out;
  // Which of --degree, --bins, --ridge were given (the others are searched).
  bool degree_given = false;
  bool bins_given = false;
  bool ridge_given = false;
};

std::string unitOf(CoefficientId input) {
  return input == CoefficientId::kK3 ? "rad" : "m";
}

std::string number(double v, const char* spec = "{:.4f}") {
  return std::isnan(v) ? std::string("nan") : fmt::format(fmt::runtime(spec), v);
}

template <typename T>
std::string list(const std::vector<T>& values) {
  std::string out;
  for (const T& v : values)
    out += fmt::format("{}{:g}", out.empty() ? "" : ",", static_cast<double>(v));
  return out;
}

std::string foldsText(const CrossValidationOptions& cv, std::size_t groups) {
  return cv.group_by.empty()
             ? fmt::format("{}-fold cross-validation over single samples (seed {})", cv.folds,
                           cv.seed)
             : fmt::format("grouped {}-fold cross-validation by {} (seed {}, {} groups)", cv.folds,
                           cv.group_by, cv.seed, groups);
}

// The grid of the search: the default grid, with every given hyperparameter fixed.
HyperparameterGrid searchGrid(const LearnOptions& o) {
  HyperparameterGrid grid;
  if (o.degree_given) grid.degrees = {o.degree};
  if (o.bins_given) grid.bins_per_axis = {o.bins};
  if (o.ridge_given) grid.ridge_lambdas = {o.ridge};
  return grid;
}

void printSearch(const HyperparameterSearch& search) {
  const HyperparameterGrid& grid = search.grid;
  std::cout << fmt::format(
      "hyperparameter search: {} candidates (degree {} x bins {} x ridge {}), {}\n",
      search.candidates.size(), list(grid.degrees), list(grid.bins_per_axis),
      list(grid.ridge_lambdas), foldsText(search.options, search.groups));
  std::cout << fmt::format("  {:>4}  {:>6}  {:>4}  {:>6}  {:>8}  {:>8}  {:>8}  {:>7}\n", "rank",
                           "degree", "bins", "ridge", "r2", "rmse", "spearman", "outside");
  const std::vector<std::size_t> order = search.ranking();
  std::size_t validated = 0;
  std::size_t shown = 0;
  for (const std::size_t i : order) {
    const HyperparameterCandidate& c = search.candidates[i];
    if (!c.validated()) continue;
    ++validated;
    if (shown == kTableRows) continue;
    ++shown;
    std::cout << fmt::format("  {:>4}  {:>6}  {:>4}  {:>6g}  {:>8}  {:>8}  {:>8}  {:>7}{}\n", shown,
                             c.degree, c.bins_per_axis, c.ridge_lambda, number(c.quality.r2),
                             number(c.quality.rmse), number(c.quality.spearman),
                             c.outside_training_bounds, i == search.best ? "  <- chosen" : "");
  }
  if (validated > shown) {
    std::cout << fmt::format("  ({} more validated candidates)\n", validated - shown);
  }
  for (const std::size_t i : order) {
    const HyperparameterCandidate& c = search.candidates[i];
    if (c.validated()) continue;
    std::cout << fmt::format("  {:>4}  {:>6}  {:>4}  {:>6g}  failed: {}\n", "-", c.degree,
                             c.bins_per_axis, c.ridge_lambda, c.failure);
  }
  std::cout << fmt::format(
      "  chosen: the simplest (lowest degree, then fewest bins, then largest ridge) of those "
      "within {:g} of the best r2\n",
      kValidationR2Tie);
}

std::string hyperparameterSource(const SurfaceValidation& v) {
  std::vector<std::string> searched;
  if (v.degree_searched) searched.emplace_back("degree");
  if (v.bins_searched) searched.emplace_back("bins");
  if (v.ridge_searched) searched.emplace_back("ridge");
  if (searched.empty()) return "given";
  std::string names;
  for (std::size_t i = 0; i < searched.size(); ++i) {
    names += (i == 0 ? "" : (i + 1 == searched.size() ? " and " : ", ")) + searched[i];
  }
  return fmt::format("{} chosen by validation ({} candidates){}", names, v.candidates,
                     searched.size() == 3 ? "" : ", the rest given");
}

void runLearn(LearnOptions o) {
  const std::vector<CoefficientId> inputs = parseInputList(o.inputs);
  if (!(std::isfinite(o.ridge) && o.ridge >= 0.0)) {
    throw InputError(fmt::format("--ridge: {} is not a finite number >= 0", o.ridge));
  }
  if (o.folds < 0 || o.folds == 1) {
    throw InputError(fmt::format(
        "--folds: {} is not a number of folds (at least 2, or 0 for no validation)", o.folds));
  }
  FitOptions fit;
  fit.degree = o.degree;
  fit.ridge_lambda = o.ridge;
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
  CrossValidationOptions cv;  // used only when o.folds > 0
  cv.folds = std::max(o.folds, 2);
  cv.group_by = o.group_by == "none" ? std::string() : o.group_by;
  cv.seed = o.cv_seed;
  if (o.group_by.empty()) throw InputError("--group-by: give a column name, or none");

  const SampleSet samples = loadSampleSet(o.samples, inputs);
  const bool validate = o.folds > 0;
  const bool search = validate && !(o.degree_given && o.bins_given && o.ridge_given);
  std::optional<SurfaceValidation> record;
  std::size_t groups = 0;
  if (search) {
    const HyperparameterSearch result =
        searchHyperparameters(samples, inputs, searchGrid(o), fit, cv);
    printSearch(result);
    groups = result.groups;
    const HyperparameterCandidate& best = result.chosen();
    fit.degree = best.degree;
    fit.ridge_lambda = best.ridge_lambda;
    bins.bins_per_axis = best.bins_per_axis;
    record = surfaceValidation(result);
  }

  const TrainingPoints points = discretiseSamples(samples, inputs, bins);
  DecisionSurface surface = DecisionSurface::fit(points, fit);
  if (validate && !search) {
    const CrossValidation result = crossValidate(samples, inputs, bins, fit, cv);
    groups = result.groups;
    record = surfaceValidation(result);
  }
  if (record) surface = surface.withValidation(*record);
  surface.save(o.out);

  const FitStatistics& s = surface.statistics();
  std::string bounds;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    bounds += fmt::format("{}{} [{:.6g}, {:.6g}] {}", i ? ", " : "", inputName(inputs[i]),
                          surface.lowerBounds()[static_cast<Eigen::Index>(i)],
                          surface.upperBounds()[static_cast<Eigen::Index>(i)], unitOf(inputs[i]));
  }
  std::string validation = "none (--folds 0)\n";
  if (record) {
    validation = fmt::format(
        "{}\n"
        "  held-out quality  rmse {}, r2 {}, Spearman {}, n {} ({} outside their fold's training "
        "bounds)\n",
        foldsText(cv, groups), number(record->rmse, "{:.6g}"), number(record->r2),
        number(record->spearman), record->n, record->outside_training_bounds);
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
      "  ridge lambda      {:g}\n"
      "  hyperparameters   {}\n"
      "  validation        {}"
      "wrote {}\n",
      fit.degree, formatInputList(inputs), samples.size(), bins.bins_per_axis, points.size(),
      s.points, s.terms, s.rank, s.rms_residual, s.max_abs_residual, s.condition_number, bounds,
      surface.clampsPredictions()
          ? fmt::format("clamped to the training slip range [{:.6g}, {:.6g}]",
                        surface.predictionLower(), surface.predictionUpper())
          : std::string("not clamped (the bare polynomial)"),
      surface.ridgeLambda(), record ? hyperparameterSource(*record) : std::string("given"),
      validation, o.out);
}

}  // namespace

void addLearnCommand(CLI::App& app) {
  auto options = std::make_shared<LearnOptions>();
  CLI::App* sub = app.add_subcommand(
      "learn",
      "Fit a decision surface (predicted slip as a polynomial in chosen terrain coefficients) "
      "to a slip sample file: bin the samples on a regular grid, fit the bin means by least "
      "squares, save the surface as JSON and print the fit statistics. The surface's "
      "out-of-sample quality is measured by grouped k-fold cross-validation (whole trials held "
      "out); the degree, bins and ridge penalty not given are chosen by it from the grid degree "
      "1..4 x bins 5,8,10,15 x ridge 0,0.001,0.01,0.1. See docs/learning.md.");
  sub->add_option("--samples", options->samples,
                  "Sample file: CSV with header K1,K2,K3,K4,slip (+ descriptive columns).")
      ->required();
  sub->add_option("--inputs", options->inputs,
                  "Comma-separated inputs of the polynomial, any of K1..K4, e.g. K1,K2,K3.")
      ->required();
  CLI::Option* bins =
      sub->add_option("--bins", options->bins,
                      "Bins per input axis (default: chosen by validation; 10 with --folds 0).");
  CLI::Option* degree = sub->add_option(
      "--degree", options->degree,
      "Total degree of the polynomial (default: chosen by validation; 3 with --folds 0).");
  CLI::Option* ridge = sub->add_option(
      "--ridge", options->ridge,
      "Ridge penalty lambda >= 0 on the coefficients of the scaled inputs, per training point "
      "(default: chosen by validation; 0 with --folds 0).");
  sub->add_option("--solver", options->solver,
                  "Least-squares solver: qr (column-pivoting QR, default) or svd.");
  sub->add_option("--clamp", options->clamp,
                  "Prediction clamp: training-range (default: P is limited to the smallest and "
                  "largest training-point slip) or none (the bare polynomial).");
  sub->add_option("--folds", options->folds,
                  "Folds of the cross-validation (default 5; 0: no validation, and no search).");
  sub->add_option("--group-by", options->group_by,
                  "Descriptive column whose values are held out together (default trial); "
                  "none: folds of single samples.");
  sub->add_option("--cv-seed", options->cv_seed,
                  "Seed of the assignment of groups to folds (default 1).");
  sub->add_option("--out", options->out, "Output decision surface (.json).")->required();
  sub->callback([options, bins, degree, ridge] {
    LearnOptions o = *options;
    o.bins_given = bins->count() > 0;
    o.degree_given = degree->count() > 0;
    o.ridge_given = ridge->count() > 0;
    runLearn(o);
  });
}

}  // namespace foothold::cli
