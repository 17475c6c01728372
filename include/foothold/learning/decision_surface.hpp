// The decision surface: predicted slip as a polynomial in terrain coefficients.
//
// P(K) = Σ c_t · m_t(u), where m_t are the monomials of total degree ≤ D
// (polynomial_basis.hpp) and u are the chosen inputs scaled to [−1, 1] with
// the training bounds: u_i = (K_i − mid_i) / half_range_i. Scaling keeps the
// least-squares problem well conditioned whatever the units of K; the fit
// uses a rank-revealing factorisation (column-pivoting Householder QR, or SVD
// as a cross-check), never the normal equations of the paper's eq. 7, which
// square the condition number. A design that cannot determine the polynomial
// (too few points, an input that never varies, …) is an InputError, not a
// garbage fit.
//
// Predictions are clamped, by default, to the range of slip the surface was
// fitted to (the smallest and largest training-point mean): a polynomial
// between and beyond sparse bins is no evidence, and a selector that
// minimises P would otherwise seek its artefacts — the rocky scene showed a
// cubic predicting slip −2.3 on stone flanks where no bin lay, so the learned
// planner stepped on stones twice as often as the nominal gait
// (docs/learning.md, "Prediction range").
//
// An optional ridge penalty λ·Σ c_t² on every coefficient but the constant
// (in the scaled inputs, per training point) trades a little bias for less
// variance; cross-validation (cross_validation.hpp) tells whether it pays.
//
// A DecisionSurface is immutable once fitted (the "Model" of the Model/Data
// split) and safe to share between threads. Evaluation allocates nothing. It
// keeps the points it was fitted to, the fit statistics and, when it was
// measured, its out-of-sample quality (SurfaceValidation), and saves to and
// loads from a versioned JSON file (docs/learning.md).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/learning/coefficient_id.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/learning/polynomial_basis.hpp"

namespace foothold {

/// JSON format version written by save(); load() reads versions 1..this.
/// Version 2 added "prediction_clamp"; version-1 files load unclamped.
/// Version 3 added "ridge_lambda" and "validation"; older files load with
/// λ = 0 and no validation.
inline constexpr int kDecisionSurfaceFormatVersion = 3;

/// How the least-squares problem is solved.
enum class LeastSquaresSolver {
  kColumnPivotingQr,  ///< Eigen::ColPivHouseholderQR (default)
  kSvd,               ///< Eigen::BDCSVD; slower, used to cross-check
};

/// Options of DecisionSurface::fit.
struct FitOptions {
  int degree = 3;  ///< total degree D of the polynomial (0..kMaxPolynomialDegree)
  LeastSquaresSolver solver = LeastSquaresSolver::kColumnPivotingQr;
  /// A pivot (QR) or singular value (SVD) below rank_tolerance times the
  /// largest counts as zero; the design must have full rank above it.
  double rank_tolerance = 1e-10;
  /// Clamp predictions to [min, max] of the training points' slip (see the
  /// header comment); false evaluates the bare polynomial everywhere.
  bool clamp_to_training_range = true;
  /// Ridge penalty λ ≥ 0: the fit minimises (1/n)·Σ_p (P(x_p) − slip_p)² +
  /// λ·Σ_{t≥1} c_t² over the n training points, with the coefficients c_t of
  /// the monomials in the scaled inputs u ∈ [−1, 1] (the constant c_0 is not
  /// penalised), solved as an augmented least-squares problem by the same
  /// rank-revealing solver. 0 (default) is the plain least-squares fit, bit
  /// for bit. With λ > 0 the problem has full rank even when the points alone
  /// do not determine the polynomial (fewer points than terms, an input with
  /// too few distinct values for the degree), so those fits succeed.
  double ridge_lambda = 0.0;

  /// InputError naming the value when out of range.
  void validate() const;
};

/// How well the polynomial fits its training points.
struct FitStatistics {
  int points = 0;                 ///< training points (non-empty bins)
  int terms = 0;                  ///< monomials in the basis
  int rank = 0;                   ///< numerical rank of the design matrix
  double rms_residual = 0.0;      ///< sqrt(mean (P − slip)²) over the points [-]
  double max_abs_residual = 0.0;  ///< max |P − slip| over the points [-]
  /// σ_max / σ_min of the design matrix in scaled inputs (with a ridge
  /// penalty, of the augmented matrix the solver factorises).
  double condition_number = 0.0;
};

/// Out-of-sample quality of a surface's hyperparameters, measured by grouped
/// k-fold cross-validation (cross_validation.hpp), and how the
/// hyperparameters were chosen. Metrics pool the held-out predictions of all
/// folds; a metric that is undefined on the data is NaN.
struct SurfaceValidation {
  int folds = 0;           ///< k (≥ 2)
  std::string group_by;    ///< sample column the folds group by; empty: one group per sample
  std::uint64_t seed = 0;  ///< seed of the fold assignment
  std::size_t n = 0;       ///< held-out predictions (every sample once)
  std::size_t outside_training_bounds = 0;  ///< of them, outside their fold's training bounds
  double rmse = 0.0;                        ///< sqrt(mean (P − slip)²) [-]
  /// 1 − SSE/SST around the held-out mean; negative when the surface predicts
  /// worse than that mean; NaN when every held-out slip is the same.
  double r2 = std::numeric_limits<double>::quiet_NaN();
  /// Spearman's rank correlation of P and slip (ties ranked by their average
  /// rank); NaN when P or slip is constant.
  double spearman = std::numeric_limits<double>::quiet_NaN();
  /// Candidates cross-validated to choose the hyperparameters (1: none searched).
  int candidates = 1;
  /// Which hyperparameters were chosen by validation (the others were given).
  bool degree_searched = false;
  bool bins_searched = false;
  bool ridge_searched = false;

  /// InputError naming the field when a value is out of range (folds < 2,
  /// n = 0, outside_training_bounds > n, rmse negative or not finite, r2 > 1,
  /// spearman outside [−1, 1], candidates < 1).
  void validate() const;
};

/// A fitted slip predictor over a subset of K1..K4.
class DecisionSurface {
 public:
  /// Least-squares fit of a degree-`options.degree` polynomial to `points`.
  /// InputError when the points are malformed (sizes, non-finite values), an
  /// input never varies, or — without a ridge penalty — the points are fewer
  /// than the basis terms or the design is rank-deficient; each message names
  /// the problem and suggests a lower degree or fewer inputs.
  [[nodiscard]] static DecisionSurface fit(const TrainingPoints& points,
                                           const FitOptions& options = {});

  /// Parses a surface from JSON text; `source` names it in messages.
  /// InputError on malformed JSON, a missing or mistyped key, a format_version
  /// newer than kDecisionSurfaceFormatVersion, inconsistent content, or a
  /// malformed validation record.
  [[nodiscard]] static DecisionSurface fromJson(std::string_view text, const std::string& source);
  /// Reads and parses a surface file.
  [[nodiscard]] static DecisionSurface load(const std::filesystem::path& path);
  /// The JSON text save() writes; doubles are written in round-trip form so
  /// a loaded surface predicts bit-identically.
  [[nodiscard]] std::string toJson() const;
  /// Writes toJson() to `path` atomically.
  void save(const std::filesystem::path& path) const;

  /// The same surface with `validation` as its validation record (replacing
  /// any it had); InputError when the record is out of range
  /// (SurfaceValidation::validate).
  [[nodiscard]] DecisionSurface withValidation(const SurfaceValidation& validation) const;

  /// Predicted slip P at the chosen inputs of `k` (the other K are ignored).
  /// NaN if a chosen input is NaN. No bounds check: see inBounds().
  [[nodiscard]] double evaluate(const TerrainCoefficients& k) const noexcept {
    const std::array<double, kCoefficientCount> all = asArray(k);
    std::array<double, kCoefficientCount> u{};
    for (int i = 0; i < input_count_; ++i) {
      u[static_cast<std::size_t>(i)] =
          (all[static_cast<std::size_t>(input_index_[static_cast<std::size_t>(i)])] -
           mid_[static_cast<std::size_t>(i)]) *
          inverse_half_range_[static_cast<std::size_t>(i)];
    }
    return clampPrediction(basis_.combine(
        coefficients_, std::span<const double>(u.data(), static_cast<std::size_t>(input_count_))));
  }
  /// P at the values of the chosen inputs, in inputs() order (x.size() == inputs().size()).
  [[nodiscard]] double evaluate(std::span<const double> x) const noexcept;
  /// P for each of `k` into `out` (same size; std::invalid_argument otherwise).
  void evaluate(std::span<const TerrainCoefficients> k, std::span<double> out) const;

  /// P at `count` points given as one column per coefficient K1..K4
  /// (columns[CoefficientId]; unused inputs may be nullptr), into out[0..count);
  /// with `inside`, also inBounds() of each point (1 or 0). Bit-identical to
  /// evaluate() and inBounds() per point; the fastest way to score a window or
  /// a map (no allocation).
  void evaluateColumns(const std::array<const double*, kCoefficientCount>& columns,
                       std::size_t count, double* out,
                       std::uint8_t* inside = nullptr) const noexcept;

  /// True when every chosen input of `k` is finite and inside the training
  /// bounds, widened by 1e-9 of their range so that values equal to a bound up
  /// to rounding count as inside.
  [[nodiscard]] bool inBounds(const TerrainCoefficients& k) const noexcept {
    const std::array<double, kCoefficientCount> all = asArray(k);
    for (int i = 0; i < input_count_; ++i) {
      const auto s = static_cast<std::size_t>(i);
      const double v = all[static_cast<std::size_t>(input_index_[s])];
      // Written so that NaN fails.
      if (!(v >= accept_lower_[s] && v <= accept_upper_[s])) return false;
    }
    return true;
  }
  /// inBounds() for values in inputs() order.
  [[nodiscard]] bool inBounds(std::span<const double> x) const noexcept;

  [[nodiscard]] const std::vector<CoefficientId>& inputs() const noexcept { return inputs_; }
  [[nodiscard]] int degree() const noexcept { return basis_.degree(); }
  [[nodiscard]] const PolynomialBasis& basis() const noexcept { return basis_; }
  /// Coefficients of the monomials in the scaled inputs u (basis order).
  [[nodiscard]] std::span<const double> coefficients() const noexcept { return coefficients_; }
  /// Training bounds per input (inputs() order) [m or rad].
  [[nodiscard]] const Eigen::VectorXd& lowerBounds() const noexcept { return points_.lower; }
  [[nodiscard]] const Eigen::VectorXd& upperBounds() const noexcept { return points_.upper; }
  /// The points the surface was fitted to (bins, or raw samples).
  [[nodiscard]] const TrainingPoints& trainingPoints() const noexcept { return points_; }
  [[nodiscard]] const FitStatistics& statistics() const noexcept { return statistics_; }
  /// The ridge penalty λ the surface was fitted with (FitOptions::ridge_lambda).
  [[nodiscard]] double ridgeLambda() const noexcept { return ridge_lambda_; }
  /// The out-of-sample quality, when it was measured.
  [[nodiscard]] const std::optional<SurfaceValidation>& validation() const noexcept {
    return validation_;
  }
  /// True when predictions are clamped to [predictionLower(), predictionUpper()].
  [[nodiscard]] bool clampsPredictions() const noexcept { return clamp_; }
  /// Smallest and largest training-point slip (the clamp range).
  [[nodiscard]] double predictionLower() const noexcept { return prediction_lower_; }
  [[nodiscard]] double predictionUpper() const noexcept { return prediction_upper_; }

 private:
  DecisionSurface(TrainingPoints points, PolynomialBasis basis, std::vector<double> coefficients,
                  FitStatistics statistics, bool clamp, double ridge_lambda);

  // NaN stays NaN (both comparisons are false).
  [[nodiscard]] double clampPrediction(double p) const noexcept {
    if (!clamp_) return p;
    return p < prediction_lower_ ? prediction_lower_
                                 : (p > prediction_upper_ ? prediction_upper_ : p);
  }

  TrainingPoints points_;
  std::vector<CoefficientId> inputs_;
  PolynomialBasis basis_;
  std::vector<double> coefficients_;
  FitStatistics statistics_;
  double ridge_lambda_ = 0.0;
  std::optional<SurfaceValidation> validation_;
  bool clamp_ = false;
  double prediction_lower_ = 0.0;
  double prediction_upper_ = 0.0;
  // Precomputed from the bounds so that evaluation is a multiply per input.
  int input_count_ = 0;
  std::array<int, kCoefficientCount> input_index_{};
  std::array<double, kCoefficientCount> mid_{};
  std::array<double, kCoefficientCount> inverse_half_range_{};
  std::array<double, kCoefficientCount> accept_lower_{};
  std::array<double, kCoefficientCount> accept_upper_{};
};

}  // namespace foothold
