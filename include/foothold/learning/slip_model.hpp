// The slip model: predicted slip as a ridge regression over a basis of named
// inputs, or as a sum of boosted regression trees.
//
// A decision surface (decision_surface.hpp) is a polynomial in some of the
// terrain coefficients K1..K4, fitted to bin means. A slip model is the
// general form of the same idea: it reads any numeric inputs a sample set
// carries — K1..K4 or descriptive columns such as terrain descriptors — and
// fits every sample, not bins, with a ridge penalty that keeps a basis of a
// few hundred functions stable.
//
// Each input is standardised (z = (x − mean) / scale, with the population
// standard deviation as scale), and slip is a linear combination of basis
// functions of z: all monomials up to degree 3 (kPolynomial), or an additive
// piecewise-linear basis of hinges max(0, z − knot) at quantiles of the
// training data, optionally with the pairwise products z_a·z_b (kHinge). The
// coefficients solve the normal equations (XᵀX + λ·n·D) β = Xᵀy with an LDLT
// factorisation, D the identity without the intercept; XᵀX is accumulated
// block by block, so a fit of 100 000 rows never holds the n × p design.
// Or slip is a sum of regression trees grown by gradient boosting over the
// raw inputs (kBoostedTrees, tree_ensemble.hpp), which models the
// interactions of inputs that an additive basis cannot.
//
// A SlipModel is immutable once fitted or loaded and safe to share between
// threads; prediction allocates nothing. It saves to and loads from a
// versioned JSON file (docs/learning.md, "Slip models") with its
// cross-validation record (slip_model_search.hpp) and provenance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/learning/prediction_quality.hpp"
#include "foothold/learning/sample_set.hpp"
#include "foothold/learning/tree_ensemble.hpp"

namespace foothold {

namespace detail {
struct SlipModelPieces;  // the piece tables as the prediction kernels read them
}  // namespace detail

/// The "kind" of a slip model file.
inline constexpr std::string_view kSlipModelKind = "foothold.slip_model";
/// JSON format version: fromJson() reads versions 1..this; toJson() writes 1
/// for a ridge model (the layout of version 1) and 2 for boosted trees.
inline constexpr int kSlipModelFormatVersion = 2;
/// Largest number of inputs of a slip model.
inline constexpr std::size_t kMaxSlipModelInputs = 64;
/// Largest polynomial degree and largest number of hinge knots per input.
inline constexpr int kMaxSlipModelDegree = 3;
inline constexpr int kMaxSlipModelKnots = 20;

/// Rows of named numeric inputs and the slip measured with them.
struct SlipDataset {
  std::vector<std::string> input_names;  ///< column order of `inputs`
  std::vector<double> inputs;            ///< row-major rows() × dims()
  std::vector<double> slip;              ///< rows()
  /// Index of each row in the SampleSet it came from.
  std::vector<std::size_t> source_rows;
  /// SampleSet rows left out because some input was not finite.
  std::size_t dropped_non_finite = 0;

  [[nodiscard]] std::size_t rows() const noexcept { return slip.size(); }
  [[nodiscard]] std::size_t dims() const noexcept { return input_names.size(); }
  /// The inputs of row r (dims() values).
  [[nodiscard]] std::span<const double> row(std::size_t r) const noexcept {
    return std::span<const double>(inputs).subspan(r * dims(), dims());
  }
};

/// The dataset of `input_names` from `samples`. A name is "K1".."K4" (taken
/// from Sample::k) or a descriptive column (SampleSet::label_names), whose
/// fields are parsed as numbers ("nan" and "inf" accepted). A row with any
/// input not finite is left out and counted in dropped_non_finite. InputError
/// when input_names is empty, repeats a name or has more than
/// kMaxSlipModelInputs; when a column is missing (naming it and listing the
/// columns there are); when a field is not a number (naming row and column);
/// when a slip is not finite; and when no row is left.
[[nodiscard]] SlipDataset slipDatasetFromSamples(const SampleSet& samples,
                                                 const std::vector<std::string>& input_names);

/// The family of basis functions, or the trees.
enum class SlipBasisKind { kPolynomial, kHinge, kBoostedTrees };

/// How a slip model is fitted.
struct SlipModelOptions {
  SlipBasisKind basis = SlipBasisKind::kHinge;
  /// kPolynomial: every monomial of total degree ≤ degree (1..3) of the
  /// standardised inputs, the intercept included.
  int degree = 2;
  /// kHinge: per input, knots at the quantiles k/(knots+1), k = 1..knots, of
  /// the training data (duplicates and knots at the extremes removed); the
  /// basis is 1, then per input z and max(0, z − knot_j). 1..20.
  int knots = 6;
  /// kHinge: add the products z_a·z_b of every pair of inputs (a < b).
  bool interactions = false;
  /// λ ≥ 0, finite: penalty λ·n·‖β‖² on every coefficient but the intercept
  /// (not used by kBoostedTrees, whose penalty is trees.l2_penalty).
  double ridge_lambda = 1e-2;
  /// kBoostedTrees: how the trees are grown.
  TreeEnsembleOptions trees;
  /// Clamp predictions to [min, max] of the training slip.
  bool clamp = true;

  /// InputError naming the value when one of the basis in use or λ is out of range.
  void validate() const;
};

/// "hinge, 6 knots, lambda 0.01", "hinge, 4 knots with interactions, lambda
/// 0.1", "polynomial degree 2, lambda 0.001", "boosted trees, 200 of depth 4,
/// learning rate 0.05".
[[nodiscard]] std::string describe(const SlipModelOptions& options);

/// Pooled held-out quality of a slip model's options (slip_model_search.hpp).
struct SlipModelValidation {
  int folds = 0;           ///< k (≥ 2)
  std::string group_by;    ///< sample column the folds group by; empty: one group per sample
  std::uint64_t seed = 0;  ///< of the fold assignment
  PredictionQuality quality;
  /// Hyperparameter combinations compared (1: the options were given).
  std::size_t candidates = 1;

  /// InputError naming the field when a value is out of range (folds < 2,
  /// quality.n = 0, rmse negative or not finite, r2 > 1, spearman outside
  /// [−1, 1], candidates = 0).
  void validate() const;
};

/// How the weight k of K4 in the selector's Q = P + k·K4 was chosen for a
/// model: by walking (`foothold train`, docs/learning.md "Choosing k by
/// walking"). A planner made from the model uses `k` unless told otherwise.
struct SlipModelSelection {
  double k = 8.0;                  ///< the chosen weight [1/m], finite, ≥ 0
  std::vector<double> candidates;  ///< the weights walked, k among them
  /// Per candidate: the geometric mean over the families of the mean cost
  /// of its walks, a walk's mean slip per stance or the failure slip when it
  /// fell (the lower the better).
  std::vector<double> scores;
  std::size_t walks = 0;   ///< walks per candidate
  std::uint64_t seed = 0;  ///< of the scenes and walks

  /// InputError naming the field when the record is inconsistent (k not a
  /// candidate, sizes that differ, a value out of range, no walk).
  void validate() const;
};

/// What made a slip model file; free text, written and read back verbatim.
struct SlipModelProvenance {
  std::string command;
  std::string data_digest;
  std::size_t samples = 0;
  std::size_t groups = 0;
};

/// A fitted slip predictor over named inputs.
class SlipModel {
 public:
  /// An empty model (no inputs), to be assigned a fitted or loaded one: it
  /// predicts NaN and toJson() refuses it.
  SlipModel() = default;

  /// Standardises the inputs, builds the basis and solves the ridge normal
  /// equations (header comment). InputError when the options or the data are
  /// invalid, when rows < basisSize() + 1 ("too few samples for
  /// <describe(options)>: need at least N, have M"), when the equations are
  /// numerically singular (only possible for λ near 0) or the solution is not
  /// finite.
  [[nodiscard]] static SlipModel fit(const SlipDataset& data, const SlipModelOptions& options);
  /// One model per λ of `lambdas` (options.ridge_lambda is ignored), each the
  /// same bit for bit as fit() with that λ, for the cost of building the
  /// normal equations once: the basis does not depend on λ. InputError as
  /// fit() for the first λ that fails.
  [[nodiscard]] static std::vector<SlipModel> fitForLambdas(const SlipDataset& data,
                                                            const SlipModelOptions& options,
                                                            std::span<const double> lambdas);

  [[nodiscard]] const std::vector<std::string>& inputNames() const noexcept { return names_; }
  [[nodiscard]] const SlipModelOptions& options() const noexcept { return options_; }
  /// Number of basis functions (coefficients), the intercept included; for
  /// boosted trees the number of leaves (the fitted values).
  [[nodiscard]] std::size_t basisSize() const noexcept {
    return trees_ ? trees_->leafCount() : coefficients_.size();
  }
  /// kBoostedTrees: the trees (nullptr for a ridge model). Their inputs are
  /// the raw values, not standardised.
  [[nodiscard]] const TreeEnsemble* trees() const noexcept { return trees_.get(); }
  /// Coefficients in basis order (docs/learning.md, "Slip models"); empty for boosted trees.
  [[nodiscard]] std::span<const double> coefficients() const noexcept { return coefficients_; }
  /// Mean and scale of each input (inputNames() order): z = (x − mean) / scale.
  [[nodiscard]] std::span<const double> inputMeans() const noexcept { return mean_; }
  [[nodiscard]] std::span<const double> inputScales() const noexcept { return scale_; }
  /// kHinge: the knots of input i in standardised units, increasing (empty for kPolynomial).
  [[nodiscard]] std::span<const double> knots(std::size_t input) const noexcept;

  /// Predicted slip at x (inputNames() order). NaN when any x is not finite,
  /// when the prediction overflows (inputs near the largest double) or
  /// x.size() != inputNames().size(); clamped per options().clamp. Allocates nothing.
  [[nodiscard]] double predict(std::span<const double> x) const noexcept;
  /// Many cells at once: columns[i] holds input i of every cell, each of the
  /// size of `out`. Bit-identical to predict() per cell; allocates nothing.
  /// std::invalid_argument when the number or sizes of the columns do not match.
  void predictColumns(std::span<const std::span<const double>> columns,
                      std::span<double> out) const;

  /// The cross-validation record, when the model's options were validated.
  [[nodiscard]] const std::optional<SlipModelValidation>& validation() const noexcept {
    return validation_;
  }
  /// A copy carrying `v` as its record; InputError when it is out of range.
  [[nodiscard]] SlipModel withValidation(SlipModelValidation v) const;
  /// How k was chosen for the model, when it was (nullopt: the selector's default).
  [[nodiscard]] const std::optional<SlipModelSelection>& selection() const noexcept {
    return selection_;
  }
  /// A copy carrying `s`; InputError when it is inconsistent.
  [[nodiscard]] SlipModel withSelection(SlipModelSelection s) const;
  [[nodiscard]] const SlipModelProvenance& provenance() const noexcept { return provenance_; }
  /// A copy carrying `p`.
  [[nodiscard]] SlipModel withProvenance(SlipModelProvenance p) const;

  /// Smallest and largest training slip (the clamp range).
  [[nodiscard]] double trainingSlipMin() const noexcept { return slip_min_; }
  [[nodiscard]] double trainingSlipMax() const noexcept { return slip_max_; }

  /// The file text: pretty JSON, doubles in round-trip form, so a loaded
  /// model predicts bit for bit as the saved one. InputError for an empty model.
  [[nodiscard]] std::string toJson() const;
  /// Parses a model; `source` names it in messages. Every defect is an
  /// InputError naming the source and the key.
  [[nodiscard]] static SlipModel fromJson(std::string_view text, const std::string& source);

 private:
  // The number of basis functions options_, the inputs and the knots define.
  [[nodiscard]] std::size_t expectedBasisSize() const noexcept;
  // predict() of dims() values known to be there.
  [[nodiscard]] double predictRow(const double* x) const noexcept;
  // Fills the piece tables of an additive hinge model (hinge basis without
  // interactions) from its coefficients, means, scales and knots; clears them
  // for any other model.
  void tabulatePieces();
  // The tables, for a model that has them.
  [[nodiscard]] detail::SlipModelPieces pieces() const noexcept;
  // predictColumns() of boosted trees (sizes checked).
  void predictTreeColumns(std::span<const std::span<const double>> columns,
                          std::span<double> out) const noexcept;

  std::vector<std::string> names_;
  SlipModelOptions options_;
  std::vector<double> mean_;
  std::vector<double> scale_;
  std::vector<double> knot_values_;        // kHinge: every input's knots, concatenated
  std::vector<std::size_t> knot_offsets_;  // kHinge: input i's knots at [i], [i + 1])
  std::vector<double> coefficients_;
  // An additive hinge model is a sum over its inputs of piecewise-linear
  // functions of the raw input x: a + b·x on the piece x lies on. Input i's
  // knots (in input units) are piece_knots_[knot_offsets_[i] .. [i + 1]); its
  // pieces' intercepts and slopes start at knot_offsets_[i] + i. Empty for any
  // other model.
  std::vector<double> piece_knots_;
  std::vector<double> piece_intercepts_;
  std::vector<double> piece_slopes_;
  std::shared_ptr<const TreeEnsemble> trees_;  // kBoostedTrees; shared by copies
  double slip_min_ = 0.0;
  double slip_max_ = 0.0;
  std::optional<SlipModelValidation> validation_;
  std::optional<SlipModelSelection> selection_;
  SlipModelProvenance provenance_;
};

/// Writes model.toJson() to `path` atomically.
void saveSlipModel(const SlipModel& model, const std::filesystem::path& path);
/// Reads and parses a slip model file.
[[nodiscard]] SlipModel loadSlipModel(const std::filesystem::path& path);

/// The "kind" string of a foothold JSON model file ("foothold.slip_model",
/// "foothold.decision_surface", …), so that a caller can dispatch. InputError
/// when the file is unreadable, not JSON or has no string "kind".
[[nodiscard]] std::string modelFileKind(const std::filesystem::path& path);

}  // namespace foothold
