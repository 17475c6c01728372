// The monomial basis of a decision surface (Belter et al. 2010, eq. 6, §V-B).
//
// A full multivariate polynomial of total degree ≤ D in n variables has
// C(n + D, D) monomials x1^e1 · … · xn^en with e1 + … + en ≤ D. The basis
// fixes their order — by total degree, then lexicographically with higher
// powers of earlier variables first (1, x1, x2, x1², x1·x2, x2², …) — and
// evaluates them. The exponents are precomputed once; evaluation uses a small
// table of powers on the stack, so it allocates nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "foothold/learning/coefficient_id.hpp"

namespace foothold {

/// Highest total degree a basis may have: beyond it a least-squares fit in up
/// to four inputs is hopelessly ill-conditioned.
inline constexpr int kMaxPolynomialDegree = 10;

/// Per-variable inputs of PolynomialBasis::combineColumns (entries past
/// variables() are ignored).
struct ColumnArgs {
  std::array<const double*, kCoefficientCount> columns{};  ///< one value array per variable
  std::array<double, kCoefficientCount> offset{};          ///< u = (x − offset) · scale
  std::array<double, kCoefficientCount> scale{};
  std::array<double, kCoefficientCount> lower{};  ///< inside test bounds on x
  std::array<double, kCoefficientCount> upper{};
};

/// Monomials of total degree ≤ degree in `variables` variables.
class PolynomialBasis {
 public:
  /// The constant-only basis in one variable.
  PolynomialBasis() : PolynomialBasis(1, 0) {}
  /// InputError unless 1 ≤ variables ≤ 4 and 0 ≤ degree ≤ kMaxPolynomialDegree.
  PolynomialBasis(int variables, int degree);

  [[nodiscard]] int variables() const noexcept { return variables_; }
  [[nodiscard]] int degree() const noexcept { return degree_; }
  /// Number of monomials, C(variables + degree, degree).
  [[nodiscard]] int size() const noexcept { return static_cast<int>(exponents_.size()); }
  /// Exponent of `variable` in monomial `term`.
  [[nodiscard]] int exponent(int term, int variable) const noexcept {
    return exponents_[static_cast<std::size_t>(term)][static_cast<std::size_t>(variable)];
  }

  /// Values of all monomials at `x` (x.size() == variables(), out.size() == size()).
  void evaluate(std::span<const double> x, std::span<double> out) const noexcept;

  /// Σ coefficients[t] · monomial_t(x) (coefficients.size() == size()).
  /// Shapes up to degree kMaxUnrolledDegree run a nested Horner scheme
  /// unrolled at compile time (one multiply and one add per term); higher
  /// degrees a loop over the monomials. The two orders of operations differ
  /// in the last bits; each is deterministic.
  [[nodiscard]] double combine(std::span<const double> coefficients,
                               std::span<const double> x) const noexcept {
    if (kernel_ != nullptr) return kernel_(coefficients.data(), x.data());
    return combineGeneric(coefficients, x);
  }

  /// The same sum at `count` points given as columns, after an affine map:
  /// out[p] = Σ_t c_t · m_t(u), u_v = (columns[v][p] − offset[v]) · scale[v]
  /// for v < variables(). Bit-identical to combine() at each point, but the
  /// loop over points is compiled with the kernel inlined. When `inside` is
  /// not null, inside[p] = 1 if lower[v] ≤ columns[v][p] ≤ upper[v] for every
  /// v (0 otherwise, also for NaN), in the same pass.
  void combineColumns(std::span<const double> coefficients, const ColumnArgs& args,
                      std::size_t count, double* out, std::uint8_t* inside) const noexcept;

  /// Highest degree with an unrolled kernel.
  static constexpr int kMaxUnrolledDegree = 6;

 private:
  using Powers = std::array<std::array<double, kMaxPolynomialDegree + 1>, kCoefficientCount>;
  using Kernel = double (*)(const double* coefficients, const double* x) noexcept;
  void fillPowers(std::span<const double> x, Powers& powers) const noexcept;
  [[nodiscard]] double combineGeneric(std::span<const double> coefficients,
                                      std::span<const double> x) const noexcept;

  int variables_ = 1;
  int degree_ = 0;
  using ColumnKernel = void (*)(const double* coefficients, const ColumnArgs& args,
                                std::size_t count, double* out, std::uint8_t* inside) noexcept;
  Kernel kernel_ = nullptr;
  ColumnKernel column_kernel_ = nullptr;
  std::vector<std::array<std::uint8_t, kCoefficientCount>> exponents_;
};

}  // namespace foothold
