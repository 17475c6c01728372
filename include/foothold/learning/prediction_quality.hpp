// How well predictions match measurements: RMSE, r² and Spearman's ρ.
//
// Cross-validation (cross_validation.hpp) pools the held-out predictions of
// every fold and judges them with these three numbers: the RMSE in slip units,
// r² = 1 − SSE/SST against the mean of the measurements (the skill over
// predicting that mean: negative when the predictions are worse than it), and
// Spearman's rank correlation, which is what a selector that only ranks cells
// by predicted slip needs. They live here, apart from the folds, so that the
// same definitions serve anywhere and are tested on hand-computed cases.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace foothold {

/// Agreement of predictions with measurements.
struct PredictionQuality {
  std::size_t n = 0;  ///< pairs compared
  double rmse = 0.0;  ///< sqrt(mean (predicted − observed)²)
  /// 1 − Σ(predicted − observed)² / Σ(observed − mean observed)²; not clipped
  /// (negative: worse than predicting the mean); NaN when SST = 0.
  double r2 = std::numeric_limits<double>::quiet_NaN();
  /// Spearman's ρ of predicted and observed; NaN when either is constant.
  double spearman = std::numeric_limits<double>::quiet_NaN();
};

/// Ranks 1..n of `values` in increasing order; tied values all get the average
/// of the ranks they span (e.g. {5, 1, 5} → {2.5, 1, 2.5}). Values must not be NaN.
[[nodiscard]] std::vector<double> averageRanks(std::span<const double> values);

/// Pearson correlation of the average ranks of `a` and `b` (same size);
/// NaN when fewer than two pairs or when either has a single distinct value.
/// std::invalid_argument on a size mismatch.
[[nodiscard]] double spearmanCorrelation(std::span<const double> a, std::span<const double> b);

/// RMSE, r² and Spearman's ρ of `predicted` against `observed` (same size,
/// at least one pair, all finite). std::invalid_argument otherwise.
[[nodiscard]] PredictionQuality predictionQuality(std::span<const double> predicted,
                                                  std::span<const double> observed);

}  // namespace foothold
