#include "foothold/learning/cross_validation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>
#include <utility>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names)
    out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

// 0, 1, ..., count − 1 in an order drawn from `seed`: Fisher–Yates with an
// explicit index rule, so that the permutation is the same with every
// standard library (std::shuffle's is not specified).
std::vector<std::size_t> shuffledOrder(std::size_t count, std::uint64_t seed) {
  std::vector<std::size_t> order(count);
  for (std::size_t g = 0; g < count; ++g)
    order[g] = g;
  std::mt19937_64 rng(seed);
  for (std::size_t i = order.size(); i-- > 1;) {
    const auto j = static_cast<std::size_t>(rng() % (static_cast<std::uint64_t>(i) + 1));
    std::swap(order[i], order[j]);
  }
  return order;
}

// The group index of every sample, and the sorted distinct keys (empty per sample).
std::pair<std::vector<std::size_t>, std::vector<std::string>> groupsOf(const SampleSet& samples,
                                                                       const std::string& column) {
  std::vector<std::size_t> group(samples.size());
  if (column.empty()) {
    for (std::size_t s = 0; s < group.size(); ++s)
      group[s] = s;
    return {group, {}};
  }
  const auto it = std::find(samples.label_names.begin(), samples.label_names.end(), column);
  if (it == samples.label_names.end()) {
    throw InputError(
        "cross-validation groups the samples by column '" + column +
        "', which the samples do not have (descriptive columns: " + joined(samples.label_names) +
        "); name another column (--group-by), or use per-sample folds "
        "(--group-by none)");
  }
  const auto c = static_cast<std::size_t>(it - samples.label_names.begin());
  const std::size_t width = samples.label_names.size();
  std::vector<std::string> keys;
  keys.reserve(samples.size());
  for (std::size_t s = 0; s < samples.size(); ++s)
    keys.push_back(samples.labels[s * width + c]);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::unordered_map<std::string, std::size_t> index;
  index.reserve(keys.size());
  for (std::size_t g = 0; g < keys.size(); ++g)
    index.emplace(keys[g], g);
  for (std::size_t s = 0; s < samples.size(); ++s)
    group[s] = index.at(samples.labels[s * width + c]);
  return {group, keys};
}

}  // namespace

void CrossValidationOptions::validate() const {
  if (folds < 2) {
    throw InputError("cross-validation needs at least 2 folds, not " + std::to_string(folds));
  }
}

FoldAssignment assignFolds(const SampleSet& samples, const CrossValidationOptions& options) {
  options.validate();
  if (samples.labels.size() != samples.size() * samples.label_names.size()) {
    throw InputError("samples: " + std::to_string(samples.labels.size()) +
                     " descriptive fields do not fill " + std::to_string(samples.size()) +
                     " rows of " + std::to_string(samples.label_names.size()) + " columns");
  }
  auto [group, keys] = groupsOf(samples, options.group_by);
  const std::size_t groups = options.group_by.empty() ? samples.size() : keys.size();
  if (groups < static_cast<std::size_t>(options.folds)) {
    const std::string what =
        options.group_by.empty()
            ? std::to_string(groups) + " samples"
            : std::to_string(groups) + " distinct values of '" + options.group_by + "'";
    throw InputError("cross-validation with " + std::to_string(options.folds) +
                     " folds needs at least as many groups, but there are only " + what +
                     "; use fewer folds (--folds " +
                     std::to_string(std::max<std::size_t>(2, groups)) + ")" +
                     (options.group_by.empty() ? "" : " or per-sample folds (--group-by none)"));
  }
  const std::vector<std::size_t> order = shuffledOrder(groups, options.seed);

  FoldAssignment out;
  out.folds = options.folds;
  out.groups = groups;
  out.group_keys = std::move(keys);
  out.group_folds.assign(groups, 0);
  for (std::size_t position = 0; position < groups; ++position) {
    out.group_folds[order[position]] =
        static_cast<int>(position % static_cast<std::size_t>(options.folds));
  }
  out.fold.resize(samples.size());
  for (std::size_t s = 0; s < samples.size(); ++s)
    out.fold[s] = out.group_folds[group[s]];
  return out;
}

std::size_t countGroups(const SampleSet& samples, const std::string& group_by) {
  return group_by.empty() ? samples.size() : groupsOf(samples, group_by).second.size();
}

SampleSet drawGroups(const SampleSet& samples, const std::string& group_by, std::size_t groups,
                     std::uint64_t seed) {
  const auto [group, keys] = groupsOf(samples, group_by);
  const std::size_t available = group_by.empty() ? samples.size() : keys.size();
  if (groups > available) {
    throw InputError("cannot draw " + std::to_string(groups) + " groups of '" + group_by +
                     "' from samples that have " + std::to_string(available));
  }
  const std::vector<std::size_t> order = shuffledOrder(available, seed);
  std::vector<bool> drawn(available, false);
  for (std::size_t position = 0; position < groups; ++position)
    drawn[order[position]] = true;
  SampleSet out;
  out.label_names = samples.label_names;
  const std::size_t width = samples.label_names.size();
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (!drawn[group[s]]) continue;
    out.samples.push_back(samples.samples[s]);
    out.labels.insert(out.labels.end(),
                      samples.labels.begin() + static_cast<std::ptrdiff_t>(s * width),
                      samples.labels.begin() + static_cast<std::ptrdiff_t>((s + 1) * width));
  }
  return out;
}

CrossValidation crossValidate(const SampleSet& samples, const std::vector<CoefficientId>& inputs,
                              const DiscretiserParams& bins, const FitOptions& fit,
                              const CrossValidationOptions& options) {
  return crossValidate(samples, inputs, bins, fit, options, assignFolds(samples, options));
}

CrossValidation crossValidate(const SampleSet& samples, const std::vector<CoefficientId>& inputs,
                              const DiscretiserParams& bins, const FitOptions& fit,
                              const CrossValidationOptions& options,
                              const FoldAssignment& assignment) {
  options.validate();
  bins.validate();
  fit.validate();
  if (assignment.fold.size() != samples.size() || assignment.folds != options.folds) {
    throw InputError("cross-validation: the fold assignment is not one of these samples (" +
                     std::to_string(assignment.fold.size()) + " of " +
                     std::to_string(samples.size()) + " samples, " +
                     std::to_string(assignment.folds) + " of " + std::to_string(options.folds) +
                     " folds)");
  }
  CrossValidation out;
  out.options = options;
  out.groups = assignment.groups;
  out.predictions.assign(samples.size(), 0.0);
  std::vector<double> observed(samples.size());
  for (std::size_t s = 0; s < samples.size(); ++s)
    observed[s] = samples.samples[s].slip;

  SampleSet training;
  std::vector<std::size_t> held_out;
  for (int f = 0; f < options.folds; ++f) {
    training.samples.clear();
    held_out.clear();
    for (std::size_t s = 0; s < samples.size(); ++s) {
      if (assignment.fold[s] == f) {
        held_out.push_back(s);
      } else {
        training.samples.push_back(samples.samples[s]);
      }
    }
    const auto groups_held_out = static_cast<std::size_t>(
        std::count(assignment.group_folds.begin(), assignment.group_folds.end(), f));
    const std::string where = "cross-validation fold " + std::to_string(f + 1) + " of " +
                              std::to_string(options.folds) + " (training on " +
                              std::to_string(training.size()) + " samples of " +
                              std::to_string(assignment.groups - groups_held_out) + " groups)";
    const DecisionSurface surface = [&] {
      try {
        return DecisionSurface::fit(discretiseSamples(training, inputs, bins), fit);
      } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
      }
    }();
    FoldOutcome outcome;
    outcome.training_samples = training.size();
    outcome.held_out = held_out.size();
    outcome.training_points = surface.statistics().points;
    double squares = 0.0;
    for (const std::size_t s : held_out) {
      const TerrainCoefficients& k = samples.samples[s].k;
      const double p = surface.evaluate(k);
      if (!std::isfinite(p)) {
        throw InputError(where + ": the prediction of sample " + std::to_string(s) +
                         " is not finite");
      }
      if (!surface.inBounds(k)) ++outcome.outside_training_bounds;
      out.predictions[s] = p;
      squares += (p - observed[s]) * (p - observed[s]);
    }
    outcome.rmse =
        held_out.empty() ? 0.0 : std::sqrt(squares / static_cast<double>(held_out.size()));
    out.outside_training_bounds += outcome.outside_training_bounds;
    out.folds.push_back(outcome);
  }
  out.quality = predictionQuality(out.predictions, observed);
  return out;
}

SurfaceValidation surfaceValidation(const CrossValidationOptions& options,
                                    const PredictionQuality& quality,
                                    std::size_t outside_training_bounds) {
  SurfaceValidation v;
  v.folds = options.folds;
  v.group_by = options.group_by;
  v.seed = options.seed;
  v.n = quality.n;
  v.outside_training_bounds = outside_training_bounds;
  v.rmse = quality.rmse;
  v.r2 = quality.r2;
  v.spearman = quality.spearman;
  return v;
}

SurfaceValidation surfaceValidation(const CrossValidation& validation) {
  return surfaceValidation(validation.options, validation.quality,
                           validation.outside_training_bounds);
}

}  // namespace foothold
