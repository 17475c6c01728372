// Choosing a surface's degree, bins and ridge penalty by cross-validation.
//
// The polynomial degree, the bins per axis and the ridge penalty decide how
// closely a decision surface follows its samples; the in-sample residual
// always prefers more of the first two and none of the third, while slip
// measured on new ground does not. The search cross-validates every
// combination of a small grid on one fold assignment (cross_validation.hpp)
// and picks the one that predicts held-out slip best — the highest pooled
// validation r² — preferring the simpler model among ties. A candidate that
// cannot be fitted (too few points for its degree, a rank-deficient fold) is
// reported as such and left out of the choice.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foothold/learning/cross_validation.hpp"

namespace foothold {

/// The values tried per hyperparameter; the candidates are all combinations.
struct HyperparameterGrid {
  std::vector<int> degrees{1, 2, 3, 4};
  std::vector<int> bins_per_axis{5, 8, 10, 15};
  std::vector<double> ridge_lambdas{0.0, 1e-3, 1e-2, 1e-1};

  /// Number of candidates.
  [[nodiscard]] std::size_t size() const noexcept {
    return degrees.size() * bins_per_axis.size() * ridge_lambdas.size();
  }
  /// InputError when a list is empty, holds a repeated value, or a value out
  /// of the range of FitOptions / DiscretiserParams.
  void validate() const;
};

/// One combination and how it validated.
struct HyperparameterCandidate {
  int degree = 0;
  int bins_per_axis = 0;
  double ridge_lambda = 0.0;
  /// Why it could not be validated (a fold's fit failed); empty when it was.
  std::string failure;
  PredictionQuality quality;                ///< pooled held-out (when validated)
  std::size_t outside_training_bounds = 0;  ///< held-out samples outside their fold's bounds

  [[nodiscard]] bool validated() const noexcept { return failure.empty(); }
};

/// Every candidate of a search and the one chosen.
struct HyperparameterSearch {
  HyperparameterGrid grid;
  CrossValidationOptions options;
  std::size_t groups = 0;
  /// In grid order: degree slowest, then bins, then λ.
  std::vector<HyperparameterCandidate> candidates;
  std::size_t best = 0;  ///< index of the chosen candidate

  [[nodiscard]] const HyperparameterCandidate& chosen() const { return candidates.at(best); }
  /// Indices of all candidates: the chosen one, the other validated ones by
  /// decreasing r² (equal r² simpler first), those with an undefined r², then
  /// the failed ones (both in grid order).
  [[nodiscard]] std::vector<std::size_t> ranking() const;
};

/// Validation r² values within this of the best count as tied with it, and the
/// simplest of the tied candidates is chosen. A candidate with more terms than
/// the data need loses to the right one only by about the chance in the folds
/// (on 5000 synthetic samples of a cubic, degree 4 or 5 came out on top in 3
/// of 10 data seeds, by up to 7e-5; on collected slip samples the chance is
/// of order 1e-3), a difference worth nothing to the selector, while the
/// simpler surface extrapolates more tamely (docs/learning.md, "Validation").
inline constexpr double kValidationR2Tie = 1e-3;

/// Index of the best of `candidates` by the rule: the highest validation r²;
/// among candidates within kValidationR2Tie of it, the lowest degree, then the
/// fewest bins, then the largest λ. Failed candidates and those whose r² is
/// undefined are never chosen; nullopt when no candidate qualifies.
[[nodiscard]] std::optional<std::size_t> chooseCandidate(
    const std::vector<HyperparameterCandidate>& candidates);

/// The record a surface fitted with the chosen candidate carries: its
/// validation, `candidates` = the grid's size, and a hyperparameter counted as
/// chosen by validation when the grid offered more than one value of it.
[[nodiscard]] SurfaceValidation surfaceValidation(const HyperparameterSearch& search);

/// Cross-validates every candidate of `grid` on one fold assignment of
/// `samples` (`base` gives the solver, rank tolerance and clamp; its degree and
/// λ are replaced by the candidates'). InputError on a bad grid or options,
/// from assignFolds (missing column, too few groups), or when no candidate
/// can be validated (naming the reason of the first).
[[nodiscard]] HyperparameterSearch searchHyperparameters(const SampleSet& samples,
                                                         const std::vector<CoefficientId>& inputs,
                                                         const HyperparameterGrid& grid,
                                                         const FitOptions& base,
                                                         const CrossValidationOptions& options);

}  // namespace foothold
