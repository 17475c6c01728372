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
// A DecisionSurface is immutable once fitted (the "Model" of the Model/Data
// split) and safe to share between threads. Evaluation allocates nothing. It
// keeps the points it was fitted to and the fit statistics, and saves to and
// loads from a versioned JSON file (docs/learning.md).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/learning/polynomial_basis.hpp"
#include "foothold/learning/terrain_input.hpp"

namespace foothold {

/// JSON format version written by save(); load() reads versions 1..this.
/// Version 2 added "prediction_clamp"; version-1 files load unclamped.
inline constexpr int kDecisionSurfaceFormatVersion = 2;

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
  /// σ_max / σ_min of the design matrix in scaled inputs.
  double condition_number = 0.0;
};

/// A fitted slip predictor over a subset of K1..K4.
class DecisionSurface {
 public:
  /// Least-squares fit of a degree-`options.degree` polynomial to `points`.
  /// InputError when the points are malformed (sizes, non-finite values),
  /// fewer than the basis terms, an input never varies, or the design is
  /// rank-deficient; each message names the problem and suggests a lower
  /// degree or fewer inputs.
  [[nodiscard]] static DecisionSurface fit(const TrainingPoints& points,
                                           const FitOptions& options = {});

  /// Parses a surface from JSON text; `source` names it in messages.
  /// InputError on malformed JSON, a missing or mistyped key, a format_version
  /// newer than kDecisionSurfaceFormatVersion, or inconsistent content.
  [[nodiscard]] static DecisionSurface fromJson(std::string_view text, const std::string& source);
  /// Reads and parses a surface file.
  [[nodiscard]] static DecisionSurface load(const std::filesystem::path& path);
  /// The JSON text save() writes; doubles are written in round-trip form so
  /// a loaded surface predicts bit-identically.
  [[nodiscard]] std::string toJson() const;
  /// Writes toJson() to `path` atomically.
  void save(const std::filesystem::path& path) const;

  /// Predicted slip P at the chosen inputs of `k` (the other K are ignored).
  /// NaN if a chosen input is NaN. No bounds check: see inBounds().
  [[nodiscard]] double evaluate(const TerrainCoefficients& k) const noexcept {
    const std::array<double, kMaxTerrainInputs> all = asArray(k);
    std::array<double, kMaxTerrainInputs> u{};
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
  /// (columns[TerrainInput]; unused inputs may be nullptr), into out[0..count);
  /// with `inside`, also inBounds() of each point (1 or 0). Bit-identical to
  /// evaluate() and inBounds() per point; the fastest way to score a window or
  /// a map (no allocation).
  void evaluateColumns(const std::array<const double*, kMaxTerrainInputs>& columns,
                       std::size_t count, double* out,
                       std::uint8_t* inside = nullptr) const noexcept;

  /// True when every chosen input of `k` is finite and inside the training
  /// bounds, widened by 1e-9 of their range so that values equal to a bound up
  /// to rounding count as inside.
  [[nodiscard]] bool inBounds(const TerrainCoefficients& k) const noexcept {
    const std::array<double, kMaxTerrainInputs> all = asArray(k);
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

  [[nodiscard]] const std::vector<TerrainInput>& inputs() const noexcept { return inputs_; }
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
  /// True when predictions are clamped to [predictionLower(), predictionUpper()].
  [[nodiscard]] bool clampsPredictions() const noexcept { return clamp_; }
  /// Smallest and largest training-point slip (the clamp range).
  [[nodiscard]] double predictionLower() const noexcept { return prediction_lower_; }
  [[nodiscard]] double predictionUpper() const noexcept { return prediction_upper_; }

 private:
  DecisionSurface(TrainingPoints points, PolynomialBasis basis, std::vector<double> coefficients,
                  FitStatistics statistics, bool clamp);

  // NaN stays NaN (both comparisons are false).
  [[nodiscard]] double clampPrediction(double p) const noexcept {
    if (!clamp_) return p;
    return p < prediction_lower_ ? prediction_lower_
                                 : (p > prediction_upper_ ? prediction_upper_ : p);
  }

  TrainingPoints points_;
  std::vector<TerrainInput> inputs_;
  PolynomialBasis basis_;
  std::vector<double> coefficients_;
  FitStatistics statistics_;
  bool clamp_ = false;
  double prediction_lower_ = 0.0;
  double prediction_upper_ = 0.0;
  // Precomputed from the bounds so that evaluation is a multiply per input.
  int input_count_ = 0;
  std::array<int, kMaxTerrainInputs> input_index_{};
  std::array<double, kMaxTerrainInputs> mid_{};
  std::array<double, kMaxTerrainInputs> inverse_half_range_{};
  std::array<double, kMaxTerrainInputs> accept_lower_{};
  std::array<double, kMaxTerrainInputs> accept_upper_{};
};

}  // namespace foothold
