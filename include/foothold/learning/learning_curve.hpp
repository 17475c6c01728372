// Learning curves: how well a surface predicts held-out slip as a function
// of how much it was trained on.
//
// A validation score alone does not say whether a poor surface lacks data
// (more trials would help) or lacks inputs that explain the slip (they would
// not). The curve answers it: the same learning, cross-validated on growing
// random draws of whole trials (drawGroups), so that a curve still rising at
// the full data set asks for more trials, and a flat one for other inputs.
// Each point is a grouped k-fold cross-validation (cross_validation.hpp) of
// its draw, so its held-out r² is the number `learn` reports for that much data.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "foothold/learning/cross_validation.hpp"

namespace foothold {

/// One draw of the curve.
struct LearningCurvePoint {
  std::size_t groups = 0;   ///< trials (groups) drawn
  std::size_t samples = 0;  ///< their samples
  /// Pooled held-out quality; n = 0 when the draw could not be validated.
  PredictionQuality quality;
  std::string error;  ///< why it could not (the fit's or the folds' InputError), else empty
};

/// The draw sizes for `groups` groups in all: folds, 2·folds, 4·folds, …
/// while below `groups`, then `groups` itself; empty when groups < folds.
[[nodiscard]] std::vector<std::size_t> learningCurveSizes(std::size_t groups, int folds);

/// For each size in `sizes`, cross-validates learning over `inputs` with
/// `bins` and `fit` on drawGroups(samples, cv.group_by, size, cv.seed). A
/// draw too small for the fit (too few bins for the degree) is a point with
/// its error, not an exception. InputError for bad options, a missing group
/// column or a size beyond the groups there are.
[[nodiscard]] std::vector<LearningCurvePoint> learningCurve(
    const SampleSet& samples, const std::vector<CoefficientId>& inputs,
    const DiscretiserParams& bins, const FitOptions& fit, const CrossValidationOptions& cv,
    const std::vector<std::size_t>& sizes);

}  // namespace foothold
