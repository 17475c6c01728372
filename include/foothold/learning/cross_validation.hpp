// Grouped k-fold cross-validation of a decision surface.
//
// The fit statistics of a surface (decision_surface.hpp) describe how well it
// fits its own bins, which says little about how well it predicts the slip of
// a foot it has not seen — the only thing the selector cares about, and what
// a too high degree or too many bins make worse while the in-sample residual
// keeps falling. Cross-validation measures it: the samples are split into k
// folds, and each fold's slip is predicted by a surface learned (discretised
// and fitted exactly as `foothold learn` does) from the other k − 1 folds.
//
// Stances of one trial share the terrain, the robot's posture and the
// simulation's random state, so their slips are correlated; a fold that held
// some stances of a trial while training on the others would be judged on
// data it has half seen. The folds therefore split whole groups — the values
// of a descriptive column, `trial` by default — never the stances of one
// group. Which group goes to which fold is fixed by the seed alone
// (assignFolds), so a validation is reproducible and does not depend on the
// order of the rows in the sample file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "foothold/learning/coefficient_id.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/learning/prediction_quality.hpp"
#include "foothold/learning/sample_set.hpp"

namespace foothold {

/// Seed of the fold assignment unless one is given.
inline constexpr std::uint64_t kDefaultCrossValidationSeed = 1;

/// How the samples are split into folds.
struct CrossValidationOptions {
  int folds = 5;  ///< k, at least 2
  /// Descriptive column (SampleSet::label_names) whose values are the groups;
  /// empty: every sample is its own group (per-sample folds).
  std::string group_by = "trial";
  std::uint64_t seed = kDefaultCrossValidationSeed;  ///< of the fold assignment

  /// InputError naming the value when folds < 2.
  void validate() const;
};

/// Which fold every sample is held out in.
struct FoldAssignment {
  int folds = 0;
  std::size_t groups = 0;               ///< distinct groups
  std::vector<int> fold;                ///< per sample (SampleSet order), 0..folds−1
  std::vector<int> group_folds;         ///< fold of each group, groups in sorted key order
  std::vector<std::string> group_keys;  ///< the sorted distinct keys (empty per sample)
};

/// Deals the groups to folds: the distinct values of the group column are
/// sorted (as text), shuffled by Fisher–Yates with a std::mt19937_64 seeded
/// with `options.seed` (position i swaps with j = next() mod (i + 1), i from
/// the last down to 1), and dealt round-robin (the g-th shuffled group to
/// fold g mod k), so fold sizes in groups differ by at most one and the
/// assignment of a group depends only on the set of keys and the seed. Per
/// sample (empty group_by) the groups are the row indices 0..n−1, so there
/// the assignment follows the row order. InputError when the column is
/// missing (naming it and the columns there are) or there are fewer groups
/// than folds.
[[nodiscard]] FoldAssignment assignFolds(const SampleSet& samples,
                                         const CrossValidationOptions& options);

/// The number of groups of `samples`: distinct values of the column
/// `group_by`, or samples when it is empty. InputError when the column is missing.
[[nodiscard]] std::size_t countGroups(const SampleSet& samples, const std::string& group_by);

/// The samples of `groups` of the groups of `samples` (the distinct values of
/// the column `group_by`; empty: every sample is a group), drawn without
/// replacement: the sorted keys shuffled as assignFolds shuffles them with
/// `seed`, and the first `groups` of that order taken, so that a larger
/// draw with the same seed holds every smaller one. The rows keep their
/// order and their descriptive fields. InputError when the column is
/// missing or `groups` exceeds the distinct groups.
[[nodiscard]] SampleSet drawGroups(const SampleSet& samples, const std::string& group_by,
                                   std::size_t groups, std::uint64_t seed);

/// What happened in one fold.
struct FoldOutcome {
  std::size_t training_samples = 0;
  std::size_t held_out = 0;
  int training_points = 0;  ///< non-empty bins of the training part
  /// Held-out samples outside the fold surface's training bounds (still predicted).
  std::size_t outside_training_bounds = 0;
  double rmse = 0.0;  ///< over this fold's held-out samples
};

/// Result of a cross-validation.
struct CrossValidation {
  CrossValidationOptions options;
  std::size_t groups = 0;
  std::vector<FoldOutcome> folds;
  /// The held-out prediction of every sample (SampleSet order).
  std::vector<double> predictions;
  /// Pooled over every held-out prediction (n = number of samples).
  PredictionQuality quality;
  /// Held-out samples outside their fold's training bounds, over all folds.
  std::size_t outside_training_bounds = 0;
};

/// Cross-validates learning a surface over `inputs` with `bins` and `fit`
/// (assignFolds splits the samples): for each fold, discretises the other
/// folds' samples, fits, and predicts each held-out sample with
/// DecisionSurface::evaluate (clamped as `fit` says; samples outside the
/// training bounds are predicted too, and counted). InputError from
/// assignFolds, on bad options, or when a fold's fit fails — the message names
/// the fold and gives the fit's reason.
[[nodiscard]] CrossValidation crossValidate(const SampleSet& samples,
                                            const std::vector<CoefficientId>& inputs,
                                            const DiscretiserParams& bins, const FitOptions& fit,
                                            const CrossValidationOptions& options = {});

/// The same with the folds given (`assignment` = assignFolds(samples, options)),
/// for validating many settings on one split.
[[nodiscard]] CrossValidation crossValidate(const SampleSet& samples,
                                            const std::vector<CoefficientId>& inputs,
                                            const DiscretiserParams& bins, const FitOptions& fit,
                                            const CrossValidationOptions& options,
                                            const FoldAssignment& assignment);

/// The record a surface carries (DecisionSurface::withValidation) of pooled
/// held-out `quality` under `options`, with every hyperparameter marked as
/// given and candidates 1.
[[nodiscard]] SurfaceValidation surfaceValidation(const CrossValidationOptions& options,
                                                  const PredictionQuality& quality,
                                                  std::size_t outside_training_bounds);
/// The same for a whole cross-validation.
[[nodiscard]] SurfaceValidation surfaceValidation(const CrossValidation& validation);

}  // namespace foothold
