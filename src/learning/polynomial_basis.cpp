#include "foothold/learning/polynomial_basis.hpp"

#include <algorithm>
#include <utility>

#include "foothold/core/error.hpp"

// The column kernels are also compiled for AVX2 and AVX-512, and the
// constructor picks the best the CPU has (as the features module does, see
// docs/features.md). The module is built with -ffp-contract=off (no FMA), so
// every variant performs the same IEEE operations in the same order as
// combine(): results do not depend on the machine.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FOOTHOLD_ISA_VARIANTS 1
#define FOOTHOLD_TARGET(isa) __attribute__((target(isa)))
#else
#define FOOTHOLD_ISA_VARIANTS 0
#endif

namespace foothold {
namespace {

using Exponents = std::array<std::uint8_t, kCoefficientCount>;

// Appends every exponent vector of `variables` variables with total `degree`,
// higher powers of earlier variables first.
void appendDegree(int variables, int variable, int remaining, Exponents& current,
                  std::vector<Exponents>& out) {
  if (variable == variables - 1) {
    current[static_cast<std::size_t>(variable)] = static_cast<std::uint8_t>(remaining);
    out.push_back(current);
    return;
  }
  for (int e = remaining; e >= 0; --e) {
    current[static_cast<std::size_t>(variable)] = static_cast<std::uint8_t>(e);
    appendDegree(variables, variable + 1, remaining - e, current, out);
  }
  current[static_cast<std::size_t>(variable)] = 0;
}

constexpr std::size_t binomial(int n, int k) {
  std::size_t r = 1;
  for (int i = 1; i <= k; ++i)
    r = r * static_cast<std::size_t>(n - k + i) / static_cast<std::size_t>(i);
  return r;
}

// The exponent table of (N, D) at compile time, in the runtime basis order.
template <int N, int D>
struct FixedShape {
  static constexpr std::size_t kTerms = binomial(N + D, D);
  using Table = std::array<Exponents, kTerms>;

  static constexpr void generate(int variable, int remaining, Exponents& current, Table& out,
                                 std::size_t& next) {
    if (variable == N - 1) {
      current[static_cast<std::size_t>(variable)] = static_cast<std::uint8_t>(remaining);
      out[next++] = current;
      return;
    }
    for (int e = remaining; e >= 0; --e) {
      current[static_cast<std::size_t>(variable)] = static_cast<std::uint8_t>(e);
      generate(variable + 1, remaining - e, current, out, next);
    }
    current[static_cast<std::size_t>(variable)] = 0;
  }

  static constexpr Table table() {
    Table out{};
    std::size_t next = 0;
    for (int total = 0; total <= D; ++total) {
      Exponents current{};
      generate(0, total, current, out, next);
    }
    return out;
  }

  static constexpr Table kExponents = table();

  static constexpr std::size_t indexOf(const Exponents& e) {
    for (std::size_t t = 0; t < kTerms; ++t) {
      if (kExponents[t] == e) return t;
    }
    return kTerms;  // not reached for a valid exponent vector
  }

  static constexpr Exponents with(Exponents e, int variable, int power) {
    e[static_cast<std::size_t>(variable)] = static_cast<std::uint8_t>(power);
    return e;
  }

  // Nested Horner scheme: the part of the polynomial whose exponents of the
  // variables before V are `Prefix` is Σ_a x_V^a · (the same in variables
  // V+1.. with total degree ≤ R − a), evaluated as
  // ((q_R · x_V + q_{R−1}) · x_V + …) · x_V + q_0. One multiply and one add
  // per term, and short dependency chains.
  template <int V, int R, Exponents Prefix>
  static double horner(const double* c, const double* x) noexcept {
    auto part = [&]<int A>() -> double {
      constexpr Exponents e = with(Prefix, V, A);
      if constexpr (V == N - 1) {
        constexpr std::size_t index = indexOf(e);  // forced to compile time
        return c[index];
      } else {
        return horner<V + 1, R - A, e>(c, x);
      }
    };
    double acc = part.template operator()<R>();
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((acc = acc * x[V] + part.template operator()<R - 1 - static_cast<int>(K)>()), ...);
    }
    (std::make_index_sequence<static_cast<std::size_t>(R)>{});
    return acc;
  }

  static double combine(const double* c, const double* x) noexcept {
    return horner<0, D, Exponents{}>(c, x);
  }

  // The loop over points, inlined into one wrapper per instruction set
  // below so that each is vectorised for that set.
  [[gnu::always_inline]] static inline void columnsLoop(const double* c, const ColumnArgs& a,
                                                        std::size_t count, double* out,
                                                        std::uint8_t* inside) noexcept {
    // Local copies: stores to `out` could alias the caller's arrays, which
    // would force a reload of every coefficient and pointer per point.
    double coefficients[kTerms];
    std::copy(c, c + kTerms, coefficients);
    const double* columns[N];
    double offset[N];
    double scale[N];
    double lower[N];
    double upper[N];
    for (int v = 0; v < N; ++v) {
      const auto s = static_cast<std::size_t>(v);
      columns[v] = a.columns[s];
      offset[v] = a.offset[s];
      scale[v] = a.scale[s];
      lower[v] = a.lower[s];
      upper[v] = a.upper[s];
    }
    for (std::size_t p = 0; p < count; ++p) {
      double u[N];
      for (int v = 0; v < N; ++v)
        u[v] = (columns[v][p] - offset[v]) * scale[v];
      out[p] = horner<0, D, Exponents{}>(coefficients, u);
    }
    if (inside == nullptr) return;
    for (std::size_t p = 0; p < count; ++p) {
      bool ok = true;
      for (int v = 0; v < N; ++v) {
        const double x = columns[v][p];
        ok = ok & (x >= lower[v]) & (x <= upper[v]);  // false for NaN
      }
      inside[p] = static_cast<std::uint8_t>(ok);
    }
  }

  static void combineColumns(const double* c, const ColumnArgs& a, std::size_t count, double* out,
                             std::uint8_t* inside) noexcept {
    columnsLoop(c, a, count, out, inside);
  }
#if FOOTHOLD_ISA_VARIANTS
  FOOTHOLD_TARGET("avx2")
  static void combineColumnsAvx2(const double* c, const ColumnArgs& a, std::size_t count,
                                 double* out, std::uint8_t* inside) noexcept {
    columnsLoop(c, a, count, out, inside);
  }
  FOOTHOLD_TARGET("avx512f")
  static void combineColumnsAvx512(const double* c, const ColumnArgs& a, std::size_t count,
                                   double* out, std::uint8_t* inside) noexcept {
    columnsLoop(c, a, count, out, inside);
  }
#endif
};

using Kernel = double (*)(const double*, const double*) noexcept;
using ColumnKernel = void (*)(const double*, const ColumnArgs&, std::size_t, double*,
                              std::uint8_t*) noexcept;

template <int N, std::size_t... D>
constexpr std::array<Kernel, sizeof...(D)> kernelsFor(std::index_sequence<D...>) {
  return {&FixedShape<N, static_cast<int>(D)>::combine...};
}

// Instruction sets the column kernels are compiled for (kBaseline always).
enum class Isa { kBaseline, kAvx2, kAvx512 };

template <Isa I, int N, int D>
constexpr ColumnKernel columnKernel() {
#if FOOTHOLD_ISA_VARIANTS
  if constexpr (I == Isa::kAvx512) return &FixedShape<N, D>::combineColumnsAvx512;
  if constexpr (I == Isa::kAvx2) return &FixedShape<N, D>::combineColumnsAvx2;
#endif
  return &FixedShape<N, D>::combineColumns;
}

template <Isa I, int N, std::size_t... D>
constexpr std::array<ColumnKernel, sizeof...(D)> columnKernelsFor(std::index_sequence<D...>) {
  return {columnKernel<I, N, static_cast<int>(D)>()...};
}

template <Isa I>
constexpr auto columnKernelTable() {
  return std::array{
      columnKernelsFor<I, 1>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{}),
      columnKernelsFor<I, 2>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{}),
      columnKernelsFor<I, 3>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{}),
      columnKernelsFor<I, 4>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{})};
}

constexpr auto kColumnKernels =
    std::array{columnKernelTable<Isa::kBaseline>(), columnKernelTable<Isa::kAvx2>(),
               columnKernelTable<Isa::kAvx512>()};

// The best instruction set this CPU has, asked once.
Isa cpuIsa() noexcept {
#if FOOTHOLD_ISA_VARIANTS
  static const Isa isa = [] {
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f")) return Isa::kAvx512;
    if (__builtin_cpu_supports("avx2")) return Isa::kAvx2;
    return Isa::kBaseline;
  }();
  return isa;
#else
  return Isa::kBaseline;
#endif
}

constexpr auto kKernels =
    std::array{kernelsFor<1>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{}),
               kernelsFor<2>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{}),
               kernelsFor<3>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{}),
               kernelsFor<4>(std::make_index_sequence<PolynomialBasis::kMaxUnrolledDegree + 1>{})};

}  // namespace

PolynomialBasis::PolynomialBasis(int variables, int degree)
    : variables_(variables), degree_(degree) {
  if (variables < 1 || variables > kCoefficientCount) {
    throw InputError("a polynomial basis needs 1.." + std::to_string(kCoefficientCount) +
                     " variables, got " + std::to_string(variables));
  }
  if (degree < 0 || degree > kMaxPolynomialDegree) {
    throw InputError("polynomial degree " + std::to_string(degree) + " is out of range (0.." +
                     std::to_string(kMaxPolynomialDegree) + ")");
  }
  for (int total = 0; total <= degree; ++total) {
    Exponents current{};
    appendDegree(variables, 0, total, current, exponents_);
  }
  if (degree <= kMaxUnrolledDegree) {
    kernel_ = kKernels[static_cast<std::size_t>(variables - 1)][static_cast<std::size_t>(degree)];
    column_kernel_ =
        kColumnKernels[static_cast<std::size_t>(cpuIsa())][static_cast<std::size_t>(variables - 1)]
                      [static_cast<std::size_t>(degree)];
  }
}

void PolynomialBasis::fillPowers(std::span<const double> x, Powers& powers) const noexcept {
  for (int v = 0; v < variables_; ++v) {
    auto& p = powers[static_cast<std::size_t>(v)];
    p[0] = 1.0;
    for (int e = 1; e <= degree_; ++e) {
      p[static_cast<std::size_t>(e)] =
          p[static_cast<std::size_t>(e - 1)] * x[static_cast<std::size_t>(v)];
    }
  }
}

void PolynomialBasis::evaluate(std::span<const double> x, std::span<double> out) const noexcept {
  Powers powers;
  fillPowers(x, powers);
  for (std::size_t t = 0; t < exponents_.size(); ++t) {
    double m = 1.0;
    for (int v = 0; v < variables_; ++v) {
      m *= powers[static_cast<std::size_t>(v)][exponents_[t][static_cast<std::size_t>(v)]];
    }
    out[t] = m;
  }
}

void PolynomialBasis::combineColumns(std::span<const double> coefficients, const ColumnArgs& args,
                                     std::size_t count, double* out,
                                     std::uint8_t* inside) const noexcept {
  if (column_kernel_ != nullptr) {
    column_kernel_(coefficients.data(), args, count, out, inside);
    return;
  }
  std::array<double, kCoefficientCount> u{};
  for (std::size_t p = 0; p < count; ++p) {
    bool ok = true;
    for (int v = 0; v < variables_; ++v) {
      const auto s = static_cast<std::size_t>(v);
      const double x = args.columns[s][p];
      u[s] = (x - args.offset[s]) * args.scale[s];
      // Branch-free on purpose (the loop vectorises): & of bools, not &&.
      ok = static_cast<bool>(static_cast<int>(ok) & static_cast<int>(x >= args.lower[s]) &
                             static_cast<int>(x <= args.upper[s]));
    }
    out[p] = combineGeneric(
        coefficients, std::span<const double>(u.data(), static_cast<std::size_t>(variables_)));
    if (inside != nullptr) inside[p] = static_cast<std::uint8_t>(ok);
  }
}

double PolynomialBasis::combineGeneric(std::span<const double> coefficients,
                                       std::span<const double> x) const noexcept {
  Powers powers;
  fillPowers(x, powers);
  double sum[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t t = 0; t < exponents_.size(); ++t) {
    double m = coefficients[t];
    for (int v = 0; v < variables_; ++v) {
      const std::uint8_t e = exponents_[t][static_cast<std::size_t>(v)];
      if (e != 0) m *= powers[static_cast<std::size_t>(v)][e];
    }
    sum[t % 4] += m;
  }
  return (sum[0] + sum[1]) + (sum[2] + sum[3]);
}

}  // namespace foothold
