// Cross-validation of slip models and the search of their options.
//
// A slip model (slip_model.hpp) is judged as a decision surface is
// (cross_validation.hpp): by its pooled predictions of held-out slip under
// grouped k-fold cross-validation, the folds never splitting a group (a
// trial) of the sample set. The search cross-validates every options of a
// grid on one fold assignment and keeps the one with the highest held-out r²,
// preferring the simpler model among near ties.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foothold/learning/cross_validation.hpp"
#include "foothold/learning/prediction_quality.hpp"
#include "foothold/learning/sample_set.hpp"
#include "foothold/learning/slip_model.hpp"

namespace foothold {

/// Held-out predictions of one slip model's options.
struct SlipModelCrossValidation {
  CrossValidationOptions options;
  std::size_t groups = 0;           ///< distinct groups of the sample set
  std::vector<double> predictions;  ///< per dataset row, each from the fold it is held out in
  PredictionQuality quality;        ///< pooled over every dataset row
  /// Largest basisSize() of the folds' fits.
  std::size_t basis_size = 0;
};

/// Cross-validates `options` on `data` (rows of `samples`, data.source_rows):
/// the folds are assignFolds(samples, cv), mapped to the dataset's rows
/// through source_rows; each fold fits SlipModel::fit on the other folds'
/// rows and predicts its own. InputError on bad options, from assignFolds,
/// when `data` is not a dataset of `samples`, or when a fold's fit fails (the
/// message names the fold and gives the reason).
[[nodiscard]] SlipModelCrossValidation crossValidateSlipModel(
    const SampleSet& samples, const SlipDataset& data, const SlipModelOptions& options,
    const CrossValidationOptions& cv = {});

/// One options of a search and how it validated.
struct SlipModelCandidate {
  SlipModelOptions options;
  /// Why it could not be validated (a fold's fit failed); empty when it was.
  std::string failure;
  PredictionQuality quality;   ///< pooled held-out (when validated)
  std::size_t basis_size = 0;  ///< largest basisSize() of its folds' fits (when validated)

  [[nodiscard]] bool validated() const noexcept { return failure.empty(); }
};

/// Every candidate of a search and the one chosen.
struct SlipModelSearch {
  std::vector<SlipModelCandidate> candidates;  ///< in grid order
  std::size_t best = 0;                        ///< index of the chosen candidate
  SlipModelValidation validation;              ///< of the chosen candidate

  [[nodiscard]] const SlipModelCandidate& chosen() const { return candidates.at(best); }
};

/// Held-out r² values within this of the best count as tied with it.
inline constexpr double kSlipModelR2Tie = 1e-3;

/// Polynomial degree 1 and 2, hinge with 4 and 8 knots without interactions
/// and 4 knots with, each with λ in {1e-4, 1e-3, 1e-2, 1e-1, 1} (25 options,
/// λ fastest): the ridge learners.
[[nodiscard]] std::vector<SlipModelOptions> defaultSlipModelGrid();

/// Boosted trees of depth 3, 4 and 6 with 200 and 400 trees each, the other
/// tree options at their defaults (6 options, trees fastest).
[[nodiscard]] std::vector<SlipModelOptions> boostedTreesGrid();

/// Index of the chosen one of `candidates`: the highest r² of the validated
/// ones with a defined r²; among those within kSlipModelR2Tie of it the
/// smallest basis_size, then the largest λ, then the first. nullopt when none
/// qualifies.
[[nodiscard]] std::optional<std::size_t> chooseSlipModelCandidate(
    const std::vector<SlipModelCandidate>& candidates);

/// The candidates of `search` to compare by walking: the chosen one first,
/// then every other validated candidate of the same basis (its other ridge
/// penalties), in grid order. Held-out r² picks the basis well, but not the
/// penalty a selector walks best with: λ sets how smoothly the predictions
/// rank the cells of a window, which r² barely sees (docs/learning.md,
/// "Training the shipped model").
[[nodiscard]] std::vector<std::size_t> slipModelFinalists(const SlipModelSearch& search);

/// Cross-validates every options of `grid` on one fold assignment and chooses
/// one (chooseSlipModelCandidate). InputError on an empty grid or an invalid
/// options in it, from assignFolds, or when no candidate validates (naming the
/// reason of the first failure).
[[nodiscard]] SlipModelSearch searchSlipModel(const SampleSet& samples, const SlipDataset& data,
                                              const std::vector<SlipModelOptions>& grid,
                                              const CrossValidationOptions& cv = {});

}  // namespace foothold
