#include "foothold/learning/slip_model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace detail {
// What the piece kernels read of an additive hinge model (see
// SlipModel::tabulatePieces).
struct SlipModelPieces {
  std::size_t dims;
  const std::size_t* offsets;  // input i's knots at [offsets[i], offsets[i + 1])
  const double* knots;         // in input units
  const double* intercepts;    // input i's pieces from offsets[i] + i
  const double* slopes;
  double intercept;
  bool clamp;
  double slip_min;
  double slip_max;
};
}  // namespace detail

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// An input whose range is below this fraction of its magnitude (or below the
// absolute one) is constant up to rounding and is not scaled.
constexpr double kRelativeFlatRange = 1e-9;
constexpr double kAbsoluteFlatRange = 1e-12;
// An LDLT pivot below this fraction of its diagonal entry makes the equations singular.
constexpr double kPivotTolerance = 1e-12;
// Rows of the design built at a time while XᵀX is accumulated.
constexpr Eigen::Index kBlockRows = 256;

// Shortest round-trip text in the style of %g: 0.0001, 1e-05, 0.01, 1.
std::string shortNumber(double v) {
  char buffer[64];
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general);
  return error == std::errc{} ? std::string(buffer, end) : formatNumber(v);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names)
    out += (out.empty() ? "" : ", ") + name;
  return out;
}

// The TerrainCoefficients member called `name`, or -1.
int coefficientIndex(const std::string& name) noexcept {
  static constexpr std::array<std::string_view, 4> kNames = {"K1", "K2", "K3", "K4"};
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (name == kNames[i]) return static_cast<int>(i);
  }
  return -1;
}

void checkInputNames(const std::vector<std::string>& names, const char* what) {
  if (names.empty()) {
    throw InputError(std::string(what) +
                     ": no inputs given (expected names such as K1,K2 or descriptive columns)");
  }
  if (names.size() > kMaxSlipModelInputs) {
    throw InputError(std::string(what) + ": " + std::to_string(names.size()) +
                     " inputs, more than the " + std::to_string(kMaxSlipModelInputs) +
                     " a slip model takes");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw InputError(std::string(what) + ": an input name is empty");
    for (std::size_t j = 0; j < i; ++j) {
      if (names[i] == names[j]) {
        throw InputError(std::string(what) + ": input '" + names[i] + "' is listed twice");
      }
    }
  }
}

// predictColumns() of a model that walks its basis (for the pieces of an
// additive hinge model, see predictPiecesOn) predicts kGroupCells cells at a time where the
// compiler can target AVX2 or AVX-512 (GCC on x86-64; the CPU is asked at run time, and the widest
// vectors it runs are used): z holds one value per cell of the group and the basis below is walked
// once per group with element-wise operations, so that each cell sees exactly the operations of
// predictRow() in the same order (the module is built with -ffp-contract=off), on vectors of four
// doubles as of eight, while the CPU keeps several independent sums in flight. Elsewhere it
// predicts cell by cell. The vectors never cross a call that is not inlined into the AVX2 or
// AVX-512 function, so the ABI note GCC gives for them does not apply.
#if defined(__x86_64__) && defined(__ELF__) && defined(__GNUC__) && !defined(__clang__)
#define FOOTHOLD_SLIP_GROUPS 1
#pragma GCC diagnostic ignored "-Wpsabi"
typedef double Vec4 __attribute__((vector_size(32)));  // AVX2
typedef double Vec8 __attribute__((vector_size(64)));  // AVX-512
constexpr std::size_t kGroupCells = 16;
// The piece kernels' group: 32 cells keep 16 vectors of eight in registers.
constexpr std::size_t kPieceCells = 32;

// The values of a group of cells, with the element-wise operations the basis
// uses, on vectors of type V.
template <class V>
struct Lanes {
  static constexpr std::size_t kLanes = sizeof(V) / sizeof(double);
  static constexpr std::size_t kVecs = kGroupCells / kLanes;
  std::array<V, kVecs> v;
};
template <class V>
[[gnu::always_inline]] inline Lanes<V> operator*(const Lanes<V>& a, const Lanes<V>& b) noexcept {
  Lanes<V> r;
  for (std::size_t k = 0; k < Lanes<V>::kVecs; ++k)
    r.v[k] = a.v[k] * b.v[k];
  return r;
}
template <class V>
[[gnu::always_inline]] inline Lanes<V> operator*(double a, const Lanes<V>& b) noexcept {
  Lanes<V> r;
  for (std::size_t k = 0; k < Lanes<V>::kVecs; ++k)
    r.v[k] = a * b.v[k];
  return r;
}
template <class V>
[[gnu::always_inline]] inline Lanes<V> operator-(const Lanes<V>& a, double b) noexcept {
  Lanes<V> r;
  for (std::size_t k = 0; k < Lanes<V>::kVecs; ++k)
    r.v[k] = a.v[k] - b;
  return r;
}
template <class V>
[[gnu::always_inline]] inline Lanes<V>& operator+=(Lanes<V>& a, const Lanes<V>& b) noexcept {
  for (std::size_t k = 0; k < Lanes<V>::kVecs; ++k)
    a.v[k] += b.v[k];
  return a;
}
template <class V>
[[gnu::always_inline]] inline Lanes<V>& operator+=(Lanes<V>& a, double b) noexcept {
  for (std::size_t k = 0; k < Lanes<V>::kVecs; ++k)
    a.v[k] += b;
  return a;
}
template <class V>
[[gnu::always_inline]] inline Lanes<V> positivePart(const Lanes<V>& h) noexcept {
  Lanes<V> r;
  for (std::size_t k = 0; k < Lanes<V>::kVecs; ++k)
    r.v[k] = h.v[k] > 0.0 ? h.v[k] : V{};
  return r;
}
#else
#define FOOTHOLD_SLIP_GROUPS 0
#endif

[[gnu::always_inline]] inline double positivePart(double h) noexcept {
  return h > 0.0 ? h : 0.0;
}

[[gnu::always_inline]] inline double clampedSlip(double sum, bool clamp, double lo,
                                                 double hi) noexcept {
  if (!clamp) return sum;
  return sum < lo ? lo : (sum > hi ? hi : sum);
}

// Calls sink(t, b_t(z)) for every basis function t in basis order. The one
// definition of the basis: the fit and every prediction go through it. Z is
// double (one cell) or Lanes (a group of cells).
struct BasisShape {
  SlipBasisKind kind = SlipBasisKind::kHinge;
  int degree = 0;
  bool interactions = false;
  std::size_t dims = 0;
  const double* knots = nullptr;         // kHinge: concatenated knots
  const std::size_t* offsets = nullptr;  // kHinge: dims + 1 offsets into knots
};

template <typename Z, typename Sink>
[[gnu::always_inline]] inline void forEachBasisFunction(const BasisShape& shape, const Z* z,
                                                        Sink&& sink) noexcept {
  const std::size_t d = shape.dims;
  std::size_t t = 0;
  sink(t++, 1.0);
  if (shape.kind == SlipBasisKind::kPolynomial) {
    for (std::size_t a = 0; a < d; ++a)
      sink(t++, z[a]);
    if (shape.degree >= 2) {
      for (std::size_t a = 0; a < d; ++a) {
        for (std::size_t b = a; b < d; ++b)
          sink(t++, z[a] * z[b]);
      }
    }
    if (shape.degree >= 3) {
      for (std::size_t a = 0; a < d; ++a) {
        for (std::size_t b = a; b < d; ++b) {
          const Z ab = z[a] * z[b];
          for (std::size_t c = b; c < d; ++c)
            sink(t++, ab * z[c]);
        }
      }
    }
    return;
  }
  for (std::size_t i = 0; i < d; ++i) {
    sink(t++, z[i]);
    for (std::size_t j = shape.offsets[i]; j < shape.offsets[i + 1]; ++j) {
      sink(t++, positivePart(z[i] - shape.knots[j]));
    }
  }
  if (shape.interactions) {
    for (std::size_t a = 0; a < d; ++a) {
      for (std::size_t b = a + 1; b < d; ++b)
        sink(t++, z[a] * z[b]);
    }
  }
}

// The sum of the pieces at x, the intercept first and then input by input.
// Each knot below x adds its change of intercept and slope to the first
// piece's. Selects rather than branches, so that the group kernels below
// perform exactly these operations. An input that is not finite makes the
// sum not finite: NaN gives a + b·NaN, ±∞ gives a + b·(±∞), which is ±∞, or
// NaN when b = 0; and a sum with one such term stays ±∞ or NaN.
[[gnu::always_inline]] inline double sumOfPieces(const detail::SlipModelPieces& m,
                                                 const double* x) noexcept {
  double sum = m.intercept;
  for (std::size_t i = 0; i < m.dims; ++i) {
    const std::size_t lo = m.offsets[i], hi = m.offsets[i + 1];
    const double* a = m.intercepts + lo + i;
    const double* b = m.slopes + lo + i;
    double a_x = a[0], b_x = b[0];
    for (std::size_t j = lo; j < hi; ++j) {
      const bool above = x[i] > m.knots[j];
      a_x = above ? a_x + a[j - lo + 1] : a_x;
      b_x = above ? b_x + b[j - lo + 1] : b_x;
    }
    sum += a_x + b_x * x[i];
  }
  return sum;
}

#if FOOTHOLD_SLIP_GROUPS
// What the group kernel reads of a model.
struct GroupModel {
  BasisShape shape;
  const double* coefficients;
  const double* mean;
  const double* scale;
  bool clamp;
  double slip_min;
  double slip_max;
};

/// The widest vectors this CPU runs: 8 (AVX-512), 4 (AVX2) or 0 (neither).
int groupLanes() noexcept {
  static const int lanes = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return 8;
    return __builtin_cpu_supports("avx2") ? 4 : 0;
  }();
  return lanes;
}

template <class V>
[[gnu::always_inline]] inline void predictGroupsOn(const GroupModel& m,
                                                   std::span<const std::span<const double>> columns,
                                                   std::span<double> out) noexcept {
  constexpr std::size_t kLanes = Lanes<V>::kLanes, kVecs = Lanes<V>::kVecs;
  const std::size_t d = m.shape.dims;
  const double* c = m.coefficients;
  std::array<Lanes<V>, kMaxSlipModelInputs> z;
  for (std::size_t first = 0; first < out.size(); first += kGroupCells) {
    // The lanes past the last cell compute from zeros and are not written.
    const std::size_t cells = std::min(kGroupCells, out.size() - first);
    // 1 where every input of the cell is finite, else 0. (A comparison is
    // kept inside a select: GCC 12 does not vectorise a 64-byte mask held as
    // a value.)
    std::array<V, kVecs> finite;
    finite.fill(V{} + 1.0);
    for (std::size_t i = 0; i < d; ++i) {
      const double* column = columns[i].data() + first;
      std::array<double, kGroupCells> tail;
      if (cells < kGroupCells) {
        tail.fill(0.0);
        column = std::copy_n(column, cells, tail.data()) - cells;
      }
      for (std::size_t k = 0; k < kVecs; ++k) {
        V x;
        std::memcpy(&x, column + k * kLanes, sizeof x);
        // x − x is NaN for ±∞ and NaN: predictRow()'s isfinite.
        finite[k] = (x - x) == 0.0 ? finite[k] : V{};
        z[i].v[k] = (x - m.mean[i]) / m.scale[i];
      }
    }
    Lanes<V> sum = {};
    forEachBasisFunction(m.shape, z.data(),
                         [&sum, c](std::size_t t, const auto& v) { sum += c[t] * v; });
    for (std::size_t l = 0; l < cells; ++l) {
      const double s = sum.v[l / kLanes][l % kLanes];
      out[first + l] = finite[l / kLanes][l % kLanes] != 0.0 && std::isfinite(s)
                           ? clampedSlip(s, m.clamp, m.slip_min, m.slip_max)
                           : kNaN;
    }
  }
}

// sumOfPieces() for kCells cells at a time, element-wise: each cell
// sees exactly its operations in the same order.
template <class V, std::size_t kCells>
[[gnu::always_inline]] inline void predictPiecesOn(const detail::SlipModelPieces& m,
                                                   std::span<const std::span<const double>> columns,
                                                   std::span<double> out, std::size_t begin,
                                                   std::size_t end) noexcept {
  constexpr std::size_t kLanes = Lanes<V>::kLanes, kVecs = kCells / kLanes;
  // Built lane by lane once (V{} + x would turn −0 into +0).
  V slip_min, slip_max, nan;
  for (std::size_t l = 0; l < kLanes; ++l) {
    slip_min[l] = m.slip_min;
    slip_max[l] = m.slip_max;
    nan[l] = kNaN;
  }
  for (std::size_t first = begin; first < end; first += kCells) {
    // The lanes past the last cell compute from zeros and are not written.
    const std::size_t cells = std::min(kCells, end - first);
    V sum[kVecs];
    for (std::size_t k = 0; k < kVecs; ++k)
      sum[k] = V{} + m.intercept;
    for (std::size_t i = 0; i < m.dims; ++i) {
      const double* column = columns[i].data() + first;
      std::array<double, kCells> tail;
      if (cells < kCells) {
        tail.fill(0.0);
        column = std::copy_n(column, cells, tail.data()) - cells;
      }
      const std::size_t lo = m.offsets[i], hi = m.offsets[i + 1];
      const double* a = m.intercepts + lo + i;
      const double* b = m.slopes + lo + i;
      V x[kVecs], a_x[kVecs], b_x[kVecs];
      for (std::size_t k = 0; k < kVecs; ++k) {
        std::memcpy(&x[k], column + k * kLanes, sizeof x[k]);
        // (Scalar operands, not vectors built from them: GCC 12 fills a
        // 64-byte vector built from a double lane by lane.)
        a_x[k] = V{} + a[0];
        b_x[k] = V{} + b[0];
      }
      for (std::size_t j = lo; j < hi; ++j) {
        const double knot = m.knots[j], a_step = a[j - lo + 1], b_step = b[j - lo + 1];
        for (std::size_t k = 0; k < kVecs; ++k) {
          a_x[k] = x[k] > knot ? a_x[k] + a_step : a_x[k];
          b_x[k] = x[k] > knot ? b_x[k] + b_step : b_x[k];
        }
      }
      for (std::size_t k = 0; k < kVecs; ++k)
        sum[k] += a_x[k] + b_x[k] * x[k];
    }
    // The finite test and clampedSlip() on vectors. A cell with an input
    // that is not finite has a sum that is not finite (see sumOfPieces), so
    // the sum alone is tested: s − s is NaN for ±∞ and NaN. (Comparisons
    // stay inside selects: GCC 12 does not vectorise a 64-byte mask held as
    // a value.)
    V result[kVecs];
    for (std::size_t k = 0; k < kVecs; ++k) {
      V v = sum[k];
      if (m.clamp) v = v < slip_min ? slip_min : (v > slip_max ? slip_max : v);
      result[k] = (sum[k] - sum[k]) == 0.0 ? v : nan;
    }
    if (cells == kCells) {
      std::memcpy(out.data() + first, result, sizeof result);
    } else {
      for (std::size_t l = 0; l < cells; ++l)
        out[first + l] = result[l / kLanes][l % kLanes];
    }
  }
}

[[gnu::target("avx2")]] void predictPiecesAvx2(const detail::SlipModelPieces& m,
                                               std::span<const std::span<const double>> columns,
                                               std::span<double> out) noexcept {
  // Whole groups, then the rest a vector at a time.
  const std::size_t whole = out.size() / kPieceCells * kPieceCells;
  predictPiecesOn<Vec4, kPieceCells>(m, columns, out, 0, whole);
  predictPiecesOn<Vec4, 4>(m, columns, out, whole, out.size());
}

[[gnu::target("avx512f")]] void predictPiecesAvx512(
    const detail::SlipModelPieces& m, std::span<const std::span<const double>> columns,
    std::span<double> out) noexcept {
  const std::size_t whole = out.size() / kPieceCells * kPieceCells;
  predictPiecesOn<Vec8, kPieceCells>(m, columns, out, 0, whole);
  predictPiecesOn<Vec8, 8>(m, columns, out, whole, out.size());
}

[[gnu::target("avx2")]] void predictGroupsAvx2(const GroupModel& m,
                                               std::span<const std::span<const double>> columns,
                                               std::span<double> out) noexcept {
  predictGroupsOn<Vec4>(m, columns, out);
}

[[gnu::target("avx512f")]] void predictGroupsAvx512(
    const GroupModel& m, std::span<const std::span<const double>> columns,
    std::span<double> out) noexcept {
  predictGroupsOn<Vec8>(m, columns, out);
}
#endif

// Monomials of total degree <= degree in d variables: C(d + degree, degree).
std::size_t monomialCount(std::size_t d, int degree) noexcept {
  std::size_t count = 1;
  for (int k = 1; k <= degree; ++k)
    count = count * (d + static_cast<std::size_t>(k)) / static_cast<std::size_t>(k);
  return count;
}

void checkDataset(const SlipDataset& data) {
  checkInputNames(data.input_names, "slip model");
  const std::size_t n = data.rows();
  const std::size_t d = data.dims();
  if (n == 0) throw InputError("slip model: the dataset has no rows");
  if (data.inputs.size() != n * d) {
    throw InputError("slip model dataset: " + std::to_string(data.inputs.size()) +
                     " input values do not fill " + std::to_string(n) + " rows of " +
                     std::to_string(d) + " inputs");
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (!std::isfinite(data.slip[r])) {
      throw InputError("slip model dataset: the slip of row " + std::to_string(r) +
                       " is not finite");
    }
    for (std::size_t i = 0; i < d; ++i) {
      if (!std::isfinite(data.inputs[r * d + i])) {
        throw InputError("slip model dataset: input '" + data.input_names[i] + "' of row " +
                         std::to_string(r) + " is not finite");
      }
    }
  }
}

// The knots of one input: the values at ranks ceil(k·n/(K+1)) (k = 1..K) of
// the sorted standardised values, without those at the smallest or largest
// value (their hinge is linear or zero on the data) and without duplicates.
std::vector<double> knotsOf(std::vector<double> z, int knots) {
  std::sort(z.begin(), z.end());
  const std::size_t n = z.size();
  const auto k_total = static_cast<std::size_t>(knots);
  std::vector<double> out;
  for (std::size_t k = 1; k <= k_total; ++k) {
    const std::size_t rank = (k * n + k_total) / (k_total + 1);  // ceil(k n / (K + 1)), >= 1
    const double v = z[std::min(rank, n) - 1];
    if (v > z.front() && v < z.back() && (out.empty() || v > out.back())) out.push_back(v);
  }
  return out;
}

// The mean and scale of every input of `data` (mean and scale already sized
// dims(), scale 1); returns which inputs are constant (their mean is their
// value and their scale stays 1). InputError when one cannot be standardised.
std::vector<char> standardise(const SlipDataset& data, std::vector<double>& mean_out,
                              std::vector<double>& scale_out) {
  const std::size_t n = data.rows();
  const std::size_t d = data.dims();
  std::vector<char> constant(d, 0);
  for (std::size_t i = 0; i < d; ++i) {
    double lo = data.inputs[i];
    double hi = lo;
    double sum = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
      const double x = data.inputs[r * d + i];
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      sum += x;
    }
    const double range = hi - lo;
    if (range <= kAbsoluteFlatRange ||
        range <= kRelativeFlatRange * std::max(std::abs(lo), std::abs(hi))) {
      mean_out[i] = lo;
      constant[i] = 1;
      continue;
    }
    const double mean = sum / static_cast<double>(n);
    double squares = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
      const double e = data.inputs[r * d + i] - mean;
      squares += e * e;
    }
    const double scale = std::sqrt(squares / static_cast<double>(n));
    if (!std::isfinite(mean) || !(std::isfinite(scale) && scale > 0.0)) {
      throw InputError("slip model input '" + data.input_names[i] +
                       "': its values are too large to standardise");
    }
    mean_out[i] = mean;
    scale_out[i] = scale;
  }
  return constant;
}

}  // namespace

void SlipModelOptions::validate() const {
  switch (basis) {
    case SlipBasisKind::kPolynomial:
      if (degree < 1 || degree > kMaxSlipModelDegree) {
        throw InputError("slip model polynomial degree " + std::to_string(degree) +
                         " is out of range (1.." + std::to_string(kMaxSlipModelDegree) + ")");
      }
      break;
    case SlipBasisKind::kHinge:
      if (knots < 1 || knots > kMaxSlipModelKnots) {
        throw InputError("slip model hinge knots " + std::to_string(knots) +
                         " is out of range (1.." + std::to_string(kMaxSlipModelKnots) + ")");
      }
      break;
    case SlipBasisKind::kBoostedTrees:
      trees.validate();
      break;
    default:
      throw InputError("slip model basis kind " + std::to_string(static_cast<int>(basis)) +
                       " is unknown (polynomial, hinge or boosted trees)");
  }
  if (!(std::isfinite(ridge_lambda) && ridge_lambda >= 0.0)) {
    throw InputError("slip model ridge_lambda " + formatNumber(ridge_lambda) +
                     " must be a finite number >= 0");
  }
}

std::string describe(const SlipModelOptions& options) {
  if (options.basis == SlipBasisKind::kBoostedTrees) {
    return "boosted trees, " + std::to_string(options.trees.trees) + " of depth " +
           std::to_string(options.trees.max_depth) + ", learning rate " +
           shortNumber(options.trees.learning_rate);
  }
  const std::string lambda = ", lambda " + shortNumber(options.ridge_lambda);
  if (options.basis == SlipBasisKind::kPolynomial) {
    return "polynomial degree " + std::to_string(options.degree) + lambda;
  }
  return "hinge, " + std::to_string(options.knots) + " knots" +
         (options.interactions ? " with interactions" : "") + lambda;
}

void SlipModelValidation::validate() const {
  const auto fail = [](const std::string& what) {
    throw InputError("slip model validation record: " + what);
  };
  if (folds < 2) fail("folds = " + std::to_string(folds) + " (at least 2)");
  if (quality.n == 0) fail("n = 0 held-out predictions");
  if (!(std::isfinite(quality.rmse) && quality.rmse >= 0.0)) {
    fail("rmse = " + formatNumber(quality.rmse) + " (finite, >= 0)");
  }
  if (std::isinf(quality.r2) || quality.r2 > 1.0) {
    fail("r2 = " + formatNumber(quality.r2) + " (at most 1)");
  }
  if (std::isinf(quality.spearman) || quality.spearman < -1.0 || quality.spearman > 1.0) {
    fail("spearman = " + formatNumber(quality.spearman) + " (in [-1, 1])");
  }
  if (candidates == 0) fail("candidates = 0 (at least 1)");
}

SlipDataset slipDatasetFromSamples(const SampleSet& samples,
                                   const std::vector<std::string>& input_names) {
  checkInputNames(input_names, "slip model inputs");
  const std::size_t width = samples.label_names.size();
  if (samples.labels.size() != samples.size() * width) {
    throw InputError("samples: " + std::to_string(samples.labels.size()) +
                     " descriptive fields do not fill " + std::to_string(samples.size()) +
                     " rows of " + std::to_string(width) + " columns");
  }
  // Per input: the coefficient (0..3) or the descriptive column (4 + c).
  std::vector<std::size_t> source;
  for (const std::string& name : input_names) {
    const int k = coefficientIndex(name);
    if (k >= 0) {
      source.push_back(static_cast<std::size_t>(k));
      continue;
    }
    const auto it = std::find(samples.label_names.begin(), samples.label_names.end(), name);
    if (it == samples.label_names.end()) {
      std::vector<std::string> there = {"K1", "K2", "K3", "K4"};
      there.insert(there.end(), samples.label_names.begin(), samples.label_names.end());
      throw InputError("slip model input '" + name +
                       "' is not a column of the samples (columns: " + joined(there) + ")");
    }
    source.push_back(4 + static_cast<std::size_t>(it - samples.label_names.begin()));
  }

  SlipDataset out;
  out.input_names = input_names;
  const std::size_t d = input_names.size();
  out.inputs.reserve(samples.size() * d);
  out.slip.reserve(samples.size());
  out.source_rows.reserve(samples.size());
  std::vector<double> row(d);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const Sample& sample = samples.samples[s];
    bool finite = true;
    for (std::size_t i = 0; i < d; ++i) {
      if (source[i] < 4) {
        row[i] = asArray(sample.k)[source[i]];
      } else {
        const std::string& field = samples.labels[s * width + (source[i] - 4)];
        const std::optional<double> v = parseNumber(field);
        if (!v) {
          throw InputError("sample row " + std::to_string(s) + " (counting from 0), column '" +
                           input_names[i] + "': '" + field + "' is not a number");
        }
        row[i] = *v;
      }
      finite = finite && std::isfinite(row[i]);
    }
    if (!std::isfinite(sample.slip)) {
      throw InputError("sample row " + std::to_string(s) + " (counting from 0): slip is " +
                       formatNumber(sample.slip) + "; it must be finite");
    }
    if (!finite) {
      ++out.dropped_non_finite;
      continue;
    }
    out.inputs.insert(out.inputs.end(), row.begin(), row.end());
    out.slip.push_back(sample.slip);
    out.source_rows.push_back(s);
  }
  if (out.rows() == 0) {
    throw InputError("slip model inputs " + joined(input_names) + ": none of the " +
                     std::to_string(samples.size()) +
                     " samples has every input finite (nan or inf in each)");
  }
  return out;
}

std::size_t SlipModel::expectedBasisSize() const noexcept {
  const std::size_t d = names_.size();
  if (options_.basis == SlipBasisKind::kPolynomial) return monomialCount(d, options_.degree);
  return 1 + d + knot_values_.size() + (options_.interactions ? d * (d - 1) / 2 : 0);
}

std::span<const double> SlipModel::knots(std::size_t input) const noexcept {
  if (options_.basis != SlipBasisKind::kHinge || input + 1 >= knot_offsets_.size()) return {};
  return std::span<const double>(knot_values_)
      .subspan(knot_offsets_[input], knot_offsets_[input + 1] - knot_offsets_[input]);
}

SlipModel SlipModel::fit(const SlipDataset& data, const SlipModelOptions& options) {
  return fitForLambdas(data, options, std::span<const double>(&options.ridge_lambda, 1)).front();
}

std::vector<SlipModel> SlipModel::fitForLambdas(const SlipDataset& data,
                                                const SlipModelOptions& options,
                                                std::span<const double> lambdas) {
  if (lambdas.empty()) throw InputError("slip model: no ridge_lambda to fit");
  for (const double lambda : lambdas) {
    SlipModelOptions o = options;
    o.ridge_lambda = lambda;
    o.validate();
  }
  checkDataset(data);
  const std::size_t n = data.rows();
  const std::size_t d = data.dims();
  SlipModel model;
  model.names_ = data.input_names;
  model.options_ = options;
  model.mean_.assign(d, 0.0);
  model.scale_.assign(d, 1.0);
  // A constant input is 0 in every training row, so its basis functions are
  // zero columns and get coefficient 0 (below).
  const std::vector<char> constant = standardise(data, model.mean_, model.scale_);
  const auto standardised = [&](std::size_t r, std::size_t i) {
    return constant[i] ? 0.0 : (data.inputs[r * d + i] - model.mean_[i]) / model.scale_[i];
  };
  model.knot_offsets_.assign(1, 0);
  if (options.basis == SlipBasisKind::kHinge) {
    std::vector<double> column(n);
    for (std::size_t i = 0; i < d; ++i) {
      for (std::size_t r = 0; r < n; ++r)
        column[r] = standardised(r, i);
      const std::vector<double> k = knotsOf(column, options.knots);
      model.knot_values_.insert(model.knot_values_.end(), k.begin(), k.end());
      model.knot_offsets_.push_back(model.knot_values_.size());
    }
  }
  const auto [lo, hi] = std::minmax_element(data.slip.begin(), data.slip.end());
  model.slip_min_ = *lo;
  model.slip_max_ = *hi;

  if (options.basis == SlipBasisKind::kBoostedTrees) {
    // λ is not the trees' penalty: one ensemble serves every λ asked for.
    if (n < 2) {
      throw InputError("too few samples for " + describe(options) + ": need at least 2, have " +
                       std::to_string(n));
    }
    model.trees_ = std::make_shared<const TreeEnsemble>(
        TreeEnsemble::grow(data.inputs, d, data.slip, options.trees));
    std::vector<SlipModel> models(lambdas.size(), model);
    for (std::size_t k = 0; k < lambdas.size(); ++k)
      models[k].options_.ridge_lambda = lambdas[k];
    return models;
  }

  const std::size_t p = model.expectedBasisSize();
  if (n < p + 1) {
    SlipModelOptions described = options;
    described.ridge_lambda = lambdas.front();
    throw InputError("too few samples for " + describe(described) + ": need at least " +
                     std::to_string(p + 1) + ", have " + std::to_string(n));
  }
  const auto pp = static_cast<Eigen::Index>(p);
  const BasisShape shape{options.basis,
                         options.degree,
                         options.interactions,
                         d,
                         model.knot_values_.data(),
                         model.knot_offsets_.data()};
  Eigen::MatrixXd xtx = Eigen::MatrixXd::Zero(pp, pp);
  Eigen::VectorXd xty = Eigen::VectorXd::Zero(pp);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(kBlockRows, pp);
  Eigen::VectorXd y(kBlockRows);
  std::array<double, kMaxSlipModelInputs> z{};
  for (std::size_t first = 0; first < n; first += static_cast<std::size_t>(kBlockRows)) {
    const auto m =
        static_cast<Eigen::Index>(std::min(n - first, static_cast<std::size_t>(kBlockRows)));
    for (Eigen::Index b = 0; b < m; ++b) {
      const std::size_t r = first + static_cast<std::size_t>(b);
      for (std::size_t i = 0; i < d; ++i)
        z[i] = standardised(r, i);
      double* out = block.row(b).data();
      forEachBasisFunction(shape, z.data(), [out](std::size_t t, double v) { out[t] = v; });
      y[b] = data.slip[r];
    }
    const auto rows = block.topRows(m);
    xtx.selfadjointView<Eigen::Lower>().rankUpdate(rows.transpose());
    xty.noalias() += rows.transpose() * y.head(m);
  }
  std::vector<SlipModel> models;
  models.reserve(lambdas.size());
  for (const double lambda : lambdas) {
    SlipModel& m = models.emplace_back(model);
    m.options_.ridge_lambda = lambda;
    Eigen::MatrixXd a = xtx;
    const double penalty = lambda * static_cast<double>(n);
    for (Eigen::Index j = 1; j < pp; ++j) {
      a(j, j) += penalty;
      // A basis function that is zero on every training row (e.g. of a
      // constant input) has a zero row and column: give it coefficient 0.
      if (a(j, j) == 0.0) a(j, j) = 1.0;
    }
    const Eigen::LDLT<Eigen::MatrixXd, Eigen::Lower> ldlt(a);
    // Pivot k over the diagonal entry it started from (in pivoting order) is
    // the share of its basis function not explained by the functions pivoted
    // before it: near 0, the function is a combination of them.
    const Eigen::VectorXd start = ldlt.transpositionsP() * Eigen::VectorXd(a.diagonal());
    const Eigen::VectorXd pivots = ldlt.vectorD();
    bool singular = ldlt.info() != Eigen::Success;
    for (Eigen::Index k = 0; k < pp && !singular; ++k)
      singular = !(pivots[k] > kPivotTolerance * start[k]);
    if (singular) {
      throw InputError("slip model " + describe(m.options_) + ": the normal equations of the " +
                       std::to_string(n) + " samples are singular (the basis functions are " +
                       "linearly dependent on the data); use a ridge penalty lambda > 0 or a " +
                       "smaller basis");
    }
    const Eigen::VectorXd beta = ldlt.solve(xty);
    if (!beta.allFinite()) {
      throw InputError("slip model " + describe(m.options_) +
                       ": the fitted coefficients are not finite");
    }
    m.coefficients_.assign(beta.data(), beta.data() + beta.size());
    m.tabulatePieces();
  }
  return models;
}

detail::SlipModelPieces SlipModel::pieces() const noexcept {
  return {names_.size(),
          knot_offsets_.data(),
          piece_knots_.data(),
          piece_intercepts_.data(),
          piece_slopes_.data(),
          coefficients_[0] + 0.0,  // no −0 (see tabulatePieces)
          options_.clamp,
          slip_min_,
          slip_max_};
}

void SlipModel::tabulatePieces() {
  piece_knots_.clear();
  piece_intercepts_.clear();
  piece_slopes_.clear();
  if (trees_ || options_.basis != SlipBasisKind::kHinge || options_.interactions ||
      coefficients_.empty()) {
    return;
  }
  // With z = (x − mean) / scale, input i adds c·z + Σ_k c_k·max(0, z − t_k)
  // (basis order: its linear term, then one hinge per knot t_k). Below every
  // knot that is b·x + a with b = c / scale, a = −b·mean; above knot t_k, x
  // adds c_k·(z − t_k), a slope change of c_k / scale and an intercept change
  // of −c_k·(mean / scale + t_k). The tables hold no −0, so that V{} + a in
  // the group kernels is a exactly.
  const auto noNegativeZero = [](double v) { return v + 0.0; };
  const std::size_t d = names_.size();
  for (std::size_t i = 0; i < d; ++i) {
    const std::size_t lo = knot_offsets_[i], hi = knot_offsets_[i + 1];
    const double* c = coefficients_.data() + 1 + i + lo;  // the linear term's
    const double b = c[0] / scale_[i];
    piece_slopes_.push_back(noNegativeZero(b));
    piece_intercepts_.push_back(noNegativeZero(-b * mean_[i]));
    for (std::size_t j = lo; j < hi; ++j) {
      const double c_k = c[1 + j - lo];
      piece_knots_.push_back(mean_[i] + scale_[i] * knot_values_[j]);
      piece_slopes_.push_back(noNegativeZero(c_k / scale_[i]));
      piece_intercepts_.push_back(noNegativeZero(-c_k * (mean_[i] / scale_[i] + knot_values_[j])));
    }
  }
}

double SlipModel::predictRow(const double* x) const noexcept {
  if (names_.empty()) return kNaN;  // an empty model
  const std::size_t d = names_.size();
  if (trees_) {
    for (std::size_t i = 0; i < d; ++i) {
      if (!std::isfinite(x[i])) return kNaN;
    }
    return clampedSlip(trees_->predict(x), options_.clamp, slip_min_, slip_max_);
  }
  if (!piece_slopes_.empty()) {
    // NaN for an input that is not finite (the sum is not finite then) and
    // for a sum that overflows.
    const double sum = sumOfPieces(pieces(), x);
    return std::isfinite(sum) ? clampedSlip(sum, options_.clamp, slip_min_, slip_max_) : kNaN;
  }
  std::array<double, kMaxSlipModelInputs> z;
  for (std::size_t i = 0; i < d; ++i) {
    if (!std::isfinite(x[i])) return kNaN;
    z[i] = (x[i] - mean_[i]) / scale_[i];
  }
  const BasisShape shape{options_.basis,      options_.degree,     options_.interactions, d,
                         knot_values_.data(), knot_offsets_.data()};
  const double* c = coefficients_.data();
  double sum = 0.0;
  forEachBasisFunction(shape, z.data(), [&sum, c](std::size_t t, double v) { sum += c[t] * v; });
  return std::isfinite(sum) ? clampedSlip(sum, options_.clamp, slip_min_, slip_max_) : kNaN;
}

double SlipModel::predict(std::span<const double> x) const noexcept {
  if (x.size() != names_.size()) return kNaN;
  return predictRow(x.data());
}

void SlipModel::predictColumns(std::span<const std::span<const double>> columns,
                               std::span<double> out) const {
  const std::size_t d = names_.size();
  if (columns.size() != d) {
    throw std::invalid_argument("SlipModel::predictColumns: " + std::to_string(columns.size()) +
                                " columns for a model of " + std::to_string(d) + " inputs");
  }
  for (std::size_t i = 0; i < d; ++i) {
    if (columns[i].size() != out.size()) {
      throw std::invalid_argument("SlipModel::predictColumns: column " + std::to_string(i) +
                                  " has " + std::to_string(columns[i].size()) + " values for " +
                                  std::to_string(out.size()) + " cells");
    }
  }
  if (trees_) {
    predictTreeColumns(columns, out);
    return;
  }
#if FOOTHOLD_SLIP_GROUPS
  if (!piece_slopes_.empty() && groupLanes() > 0) {
    if (groupLanes() == 8) {
      predictPiecesAvx512(pieces(), columns, out);
    } else {
      predictPiecesAvx2(pieces(), columns, out);
    }
    return;
  }
  if (!coefficients_.empty() && groupLanes() > 0) {
    const GroupModel m{{options_.basis, options_.degree, options_.interactions, d,
                        knot_values_.data(), knot_offsets_.data()},
                       coefficients_.data(),
                       mean_.data(),
                       scale_.data(),
                       options_.clamp,
                       slip_min_,
                       slip_max_};
    if (groupLanes() == 8) {
      predictGroupsAvx512(m, columns, out);
    } else {
      predictGroupsAvx2(m, columns, out);
    }
    return;
  }
#endif
  std::array<double, kMaxSlipModelInputs> x;
  for (std::size_t c = 0; c < out.size(); ++c) {
    for (std::size_t i = 0; i < d; ++i)
      x[i] = columns[i][c];
    out[c] = predictRow(x.data());
  }
}

void SlipModel::predictTreeColumns(std::span<const std::span<const double>> columns,
                                   std::span<double> out) const noexcept {
  // Chunks of cells in single precision on the stack, as the trees compare.
  constexpr std::size_t kChunk = 128;
  const std::size_t d = names_.size();
  std::array<std::array<float, kChunk>, kMaxSlipModelInputs> x;
  std::array<const float*, kMaxSlipModelInputs> pointers;
  std::array<float, kChunk> sums;
  std::array<bool, kChunk> known;
  for (std::size_t i = 0; i < d; ++i)
    pointers[i] = x[i].data();
  for (std::size_t first = 0; first < out.size(); first += kChunk) {
    const std::size_t n = std::min(kChunk, out.size() - first);
    known.fill(true);
    for (std::size_t i = 0; i < d; ++i) {
      for (std::size_t c = 0; c < n; ++c) {
        const double v = columns[i][first + c];
        known[c] = known[c] && std::isfinite(v);
        x[i][c] = std::isfinite(v) ? static_cast<float>(v) : 0.0F;
      }
    }
    trees_->predictColumns(pointers.data(), n, sums.data());
    for (std::size_t c = 0; c < n; ++c) {
      out[first + c] = known[c] ? clampedSlip(sums[c], options_.clamp, slip_min_, slip_max_) : kNaN;
    }
  }
}

SlipModel SlipModel::withValidation(SlipModelValidation v) const {
  v.validate();
  SlipModel copy = *this;
  copy.validation_ = std::move(v);
  return copy;
}

void SlipModelSelection::validate() const {
  const auto fail = [](const std::string& what) {
    throw InputError("slip model selection record: " + what);
  };
  const auto weight = [](double v) { return std::isfinite(v) && v >= 0.0 && v <= 1e6; };
  if (!weight(k)) fail("k = " + formatNumber(k) + " (a finite weight in 0..1e6)");
  if (candidates.empty()) fail("no candidate k");
  if (scores.size() != candidates.size()) {
    fail(std::to_string(scores.size()) + " scores for " + std::to_string(candidates.size()) +
         " candidates");
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!weight(candidates[i])) fail("candidate " + formatNumber(candidates[i]));
    if (!(std::isfinite(scores[i]) && scores[i] >= 0.0)) {
      fail("score " + formatNumber(scores[i]) + " (finite, >= 0)");
    }
  }
  if (std::find(candidates.begin(), candidates.end(), k) == candidates.end()) {
    fail("k = " + formatNumber(k) + " is not one of the candidates");
  }
  if (walks == 0) fail("walks = 0");
}

SlipModel SlipModel::withSelection(SlipModelSelection s) const {
  s.validate();
  SlipModel copy = *this;
  copy.selection_ = std::move(s);
  return copy;
}

SlipModel SlipModel::withProvenance(SlipModelProvenance p) const {
  SlipModel copy = *this;
  copy.provenance_ = std::move(p);
  return copy;
}

void saveSlipModel(const SlipModel& model, const std::filesystem::path& path) {
  writeFileAtomically(path, model.toJson());
}

}  // namespace foothold
