#include "foothold/learning/decision_surface.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

// An input whose training range is below this fraction of its magnitude (or
// below kAbsoluteFlatRange) is constant up to rounding: scaling it to [−1, 1]
// would fit the polynomial to floating-point noise.
constexpr double kRelativeFlatRange = 1e-9;
constexpr double kAbsoluteFlatRange = 1e-12;
// Values this fraction of the range outside a bound still count as inside.
constexpr double kBoundsTolerance = 1e-9;

std::string fmtDouble(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

void checkPoints(const TrainingPoints& points) {
  const auto& inputs = points.inputs;
  if (inputs.empty()) throw InputError("no terrain inputs chosen (expected e.g. K1,K2,K3)");
  if (inputs.size() > static_cast<std::size_t>(kCoefficientCount)) {
    throw InputError("more than four terrain inputs");
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (inputs[i] == inputs[j]) {
        throw InputError("terrain input " + std::string(inputName(inputs[i])) + " is chosen twice");
      }
    }
  }
  const auto d = static_cast<Eigen::Index>(inputs.size());
  const Eigen::Index n = points.x.rows();
  if (points.x.cols() != d || points.slip.size() != n ||
      points.counts.size() != static_cast<std::size_t>(n) || points.lower.size() != d ||
      points.upper.size() != d) {
    throw InputError("training points: sizes do not match (" + std::to_string(n) + " points, " +
                     std::to_string(d) + " inputs)");
  }
  if (!points.x.allFinite() || !points.slip.allFinite()) {
    throw InputError("training points: a coordinate or a slip value is not finite");
  }
  for (Eigen::Index i = 0; i < d; ++i) {
    if (!std::isfinite(points.lower[i]) || !std::isfinite(points.upper[i]) ||
        points.lower[i] > points.upper[i]) {
      throw InputError("training points: bounds of " +
                       std::string(inputName(inputs[static_cast<std::size_t>(i)])) +
                       " are not an interval");
    }
  }
}

bool isFlat(double lower, double upper) noexcept {
  const double range = upper - lower;
  return range <= kAbsoluteFlatRange ||
         range <= kRelativeFlatRange * std::max(std::abs(lower), std::abs(upper));
}

// 1 / half-range of an input; 0 for a constant input (only a degree-0 fit has one).
double inverseHalfRange(double lower, double upper) noexcept {
  const double half = 0.5 * (upper - lower);
  return half > 0.0 ? 1.0 / half : 0.0;
}

}  // namespace

void FitOptions::validate() const {
  if (degree < 0 || degree > kMaxPolynomialDegree) {
    throw InputError("polynomial degree " + std::to_string(degree) + " is out of range (0.." +
                     std::to_string(kMaxPolynomialDegree) + ")");
  }
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) {
    throw InputError("rank_tolerance " + fmtDouble(rank_tolerance) + " is out of range (0, 1)");
  }
  if (!(std::isfinite(ridge_lambda) && ridge_lambda >= 0.0)) {
    throw InputError("ridge_lambda " + fmtDouble(ridge_lambda) + " must be a finite number >= 0");
  }
}

void SurfaceValidation::validate() const {
  const auto fail = [](const std::string& what) { throw InputError("validation record: " + what); };
  if (folds < 2) fail("folds = " + std::to_string(folds) + " (at least 2)");
  if (n == 0) fail("n = 0 held-out predictions");
  if (outside_training_bounds > n) {
    fail("outside_training_bounds = " + std::to_string(outside_training_bounds) +
         " exceeds n = " + std::to_string(n));
  }
  if (!(std::isfinite(rmse) && rmse >= 0.0)) fail("rmse = " + fmtDouble(rmse) + " (finite, >= 0)");
  // NaN (undefined) is allowed for r2 and spearman; -inf is not a measurement.
  if (std::isinf(r2) || r2 > 1.0) fail("r2 = " + fmtDouble(r2) + " (at most 1)");
  if (std::isinf(spearman) || spearman < -1.0 || spearman > 1.0) {
    fail("spearman = " + fmtDouble(spearman) + " (in [-1, 1])");
  }
  if (candidates < 1) fail("candidates = " + std::to_string(candidates) + " (at least 1)");
}

DecisionSurface::DecisionSurface(TrainingPoints points, PolynomialBasis basis,
                                 std::vector<double> coefficients, FitStatistics statistics,
                                 bool clamp, double ridge_lambda)
    : points_(std::move(points)),
      inputs_(points_.inputs),
      basis_(std::move(basis)),
      coefficients_(std::move(coefficients)),
      statistics_(statistics),
      ridge_lambda_(ridge_lambda),
      clamp_(clamp),
      input_count_(static_cast<int>(inputs_.size())) {
  if (points_.slip.size() > 0) {
    prediction_lower_ = points_.slip.minCoeff();
    prediction_upper_ = points_.slip.maxCoeff();
  }
  for (int i = 0; i < input_count_; ++i) {
    const auto s = static_cast<std::size_t>(i);
    const double lower = points_.lower[i];
    const double upper = points_.upper[i];
    input_index_[s] = static_cast<int>(inputs_[s]);
    mid_[s] = 0.5 * (lower + upper);
    inverse_half_range_[s] = inverseHalfRange(lower, upper);
    const double slack = kBoundsTolerance * (upper - lower);
    accept_lower_[s] = lower - slack;
    accept_upper_[s] = upper + slack;
  }
}

DecisionSurface DecisionSurface::fit(const TrainingPoints& points, const FitOptions& options) {
  options.validate();
  checkPoints(points);
  const auto d = static_cast<Eigen::Index>(points.inputs.size());
  const Eigen::Index n = points.x.rows();
  PolynomialBasis basis(static_cast<int>(d), options.degree);
  const Eigen::Index m = basis.size();
  const std::string what = "a degree-" + std::to_string(options.degree) + " polynomial in " +
                           formatInputList(points.inputs);

  // A ridge penalty makes the problem determined whatever the points (see
  // FitOptions::ridge_lambda); without one the points must be enough.
  const bool ridge = options.ridge_lambda > 0.0;
  if (n < m && !ridge) {
    throw InputError("too few points to fit: " + std::to_string(n) + " training points, but " +
                     what + " has " + std::to_string(m) +
                     " terms; use a lower degree, fewer inputs, more bins or samples, or a "
                     "ridge penalty");
  }
  for (Eigen::Index i = 0; i < d; ++i) {
    if (options.degree > 0 && isFlat(points.lower[i], points.upper[i])) {
      const std::string name(inputName(points.inputs[static_cast<std::size_t>(i)]));
      throw InputError("input " + name + " has the same value (" + fmtDouble(points.lower[i]) +
                       ") in every sample, so " + what +
                       " is not determined (rank-deficient design); drop " + name +
                       " from the inputs");
    }
  }

  // Design matrix in scaled inputs, built with the same arithmetic as evaluate().
  const Eigen::VectorXd mid = 0.5 * (points.lower + points.upper);
  Eigen::VectorXd inverse_half(d);
  for (Eigen::Index i = 0; i < d; ++i) {
    inverse_half[i] = inverseHalfRange(points.lower[i], points.upper[i]);
  }
  Eigen::MatrixXd design(n, m);
  std::vector<double> u(static_cast<std::size_t>(d));
  std::vector<double> row(static_cast<std::size_t>(m));
  for (Eigen::Index p = 0; p < n; ++p) {
    for (Eigen::Index i = 0; i < d; ++i) {
      u[static_cast<std::size_t>(i)] = (points.x(p, i) - mid[i]) * inverse_half[i];
    }
    basis.evaluate(u, row);
    for (Eigen::Index t = 0; t < m; ++t)
      design(p, t) = row[static_cast<std::size_t>(t)];
  }

  // Ridge: min ‖A c − s‖² + n·λ·Σ_{t≥1} c_t² is the least-squares problem of
  // A stacked on sqrt(n·λ) times the identity without its constant column,
  // against s stacked on zeros. Without a penalty A and s are used as they are,
  // so λ = 0 is the plain fit bit for bit.
  Eigen::VectorXd target = points.slip;
  if (ridge) {
    const double weight = std::sqrt(static_cast<double>(n) * options.ridge_lambda);
    Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m - 1, m);
    augmented.topRows(n) = design;
    for (Eigen::Index t = 1; t < m; ++t)
      augmented(n + t - 1, t) = weight;
    design = std::move(augmented);
    target.conservativeResize(n + m - 1);
    target.tail(m - 1).setZero();
  }

  Eigen::BDCSVD<Eigen::MatrixXd> singular_values(design);
  const Eigen::VectorXd& sigma = singular_values.singularValues();
  const double condition =
      sigma[m - 1] > 0.0 ? sigma[0] / sigma[m - 1] : std::numeric_limits<double>::infinity();

  Eigen::VectorXd c;
  Eigen::Index rank = 0;
  if (options.solver == LeastSquaresSolver::kSvd) {
    Eigen::BDCSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(options.rank_tolerance);
    rank = svd.rank();
    c = svd.solve(target);
  } else {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
    qr.setThreshold(options.rank_tolerance);
    rank = qr.rank();
    c = qr.solve(target);
  }
  if (rank < m) {
    throw InputError("the design matrix is rank-deficient (rank " + std::to_string(rank) + " of " +
                     std::to_string(m) + " terms, condition number " + fmtDouble(condition) +
                     "): the " + std::to_string(n) + " training points do not determine " + what +
                     (ridge ? " even with ridge_lambda " + fmtDouble(options.ridge_lambda) : "") +
                     "; use a lower degree or fewer inputs" +
                     (ridge ? "" : ", or a ridge penalty"));
  }
  if (!c.allFinite()) throw InputError("least-squares fit of " + what + " gave non-finite terms");

  FitStatistics statistics;
  statistics.points = static_cast<int>(n);
  statistics.terms = static_cast<int>(m);
  statistics.rank = static_cast<int>(rank);
  statistics.condition_number = condition;
  // The statistics describe the polynomial itself: computed unclamped.
  DecisionSurface surface(points, std::move(basis), std::vector<double>(c.data(), c.data() + m),
                          statistics, false, options.ridge_lambda);
  double squares = 0.0;
  double worst = 0.0;
  for (Eigen::Index p = 0; p < n; ++p) {
    for (Eigen::Index i = 0; i < d; ++i)
      u[static_cast<std::size_t>(i)] = points.x(p, i);
    const double r = surface.evaluate(std::span<const double>(u)) - points.slip[p];
    squares += r * r;
    worst = std::max(worst, std::abs(r));
  }
  surface.statistics_.rms_residual = std::sqrt(squares / static_cast<double>(n));
  surface.statistics_.max_abs_residual = worst;
  surface.clamp_ = options.clamp_to_training_range;
  return surface;
}

DecisionSurface DecisionSurface::withValidation(const SurfaceValidation& validation) const {
  validation.validate();
  DecisionSurface out = *this;
  out.validation_ = validation;
  return out;
}

double DecisionSurface::evaluate(std::span<const double> x) const noexcept {
  std::array<double, kCoefficientCount> u{};
  for (int i = 0; i < input_count_; ++i) {
    const auto s = static_cast<std::size_t>(i);
    u[s] = (x[s] - mid_[s]) * inverse_half_range_[s];
  }
  return clampPrediction(basis_.combine(
      coefficients_, std::span<const double>(u.data(), static_cast<std::size_t>(input_count_))));
}

void DecisionSurface::evaluate(std::span<const TerrainCoefficients> k,
                               std::span<double> out) const {
  if (k.size() != out.size()) {
    throw std::invalid_argument("DecisionSurface::evaluate: " + std::to_string(k.size()) +
                                " inputs but " + std::to_string(out.size()) + " outputs");
  }
  for (std::size_t p = 0; p < k.size(); ++p)
    out[p] = evaluate(k[p]);
}

void DecisionSurface::evaluateColumns(const std::array<const double*, kCoefficientCount>& columns,
                                      std::size_t count, double* out,
                                      std::uint8_t* inside) const noexcept {
  ColumnArgs args;
  for (int i = 0; i < input_count_; ++i) {
    const auto s = static_cast<std::size_t>(i);
    args.columns[s] = columns[static_cast<std::size_t>(input_index_[s])];
  }
  args.offset = mid_;
  args.scale = inverse_half_range_;
  args.lower = accept_lower_;
  args.upper = accept_upper_;
  basis_.combineColumns(coefficients_, args, count, out, inside);
  if (clamp_) {
    for (std::size_t p = 0; p < count; ++p)
      out[p] = clampPrediction(out[p]);
  }
}

bool DecisionSurface::inBounds(std::span<const double> x) const noexcept {
  for (int i = 0; i < input_count_; ++i) {
    const auto s = static_cast<std::size_t>(i);
    if (!(x[s] >= accept_lower_[s] && x[s] <= accept_upper_[s])) return false;
  }
  return true;
}

}  // namespace foothold
