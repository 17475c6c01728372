#include "foothold/learning/polynomial_basis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

long long binomial(int n, int k) {
  long long r = 1;
  for (int i = 1; i <= k; ++i)
    r = r * (n - k + i) / i;
  return r;
}

TEST(PolynomialBasis, HasEveryMonomialOfDegreeAtMostDOnce) {
  for (int n = 1; n <= 4; ++n) {
    for (int d = 0; d <= kMaxPolynomialDegree; ++d) {
      const PolynomialBasis basis(n, d);
      ASSERT_EQ(basis.size(), binomial(n + d, d)) << n << " " << d;
      std::set<std::vector<int>> seen;
      int previous_degree = 0;
      for (int t = 0; t < basis.size(); ++t) {
        std::vector<int> e;
        int total = 0;
        for (int v = 0; v < n; ++v) {
          e.push_back(basis.exponent(t, v));
          total += e.back();
        }
        EXPECT_LE(total, d);
        EXPECT_GE(total, previous_degree) << "graded order";
        previous_degree = total;
        EXPECT_TRUE(seen.insert(e).second) << "repeated monomial";
      }
    }
  }
}

TEST(PolynomialBasis, OrdersByDegreeThenEarlierVariablesFirst) {
  const PolynomialBasis basis(2, 2);
  const std::vector<std::pair<int, int>> expected = {{0, 0}, {1, 0}, {0, 1},
                                                     {2, 0}, {1, 1}, {0, 2}};
  ASSERT_EQ(basis.size(), 6);
  for (int t = 0; t < 6; ++t) {
    EXPECT_EQ(basis.exponent(t, 0), expected[static_cast<std::size_t>(t)].first);
    EXPECT_EQ(basis.exponent(t, 1), expected[static_cast<std::size_t>(t)].second);
  }
}

TEST(PolynomialBasis, EvaluatesProductsOfPowers) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  // Shapes on both sides of kMaxUnrolledDegree (unrolled kernel and generic loop).
  for (const auto& [n, d] : std::vector<std::pair<int, int>>{
           {1, 0}, {2, 3}, {3, 4}, {4, 6}, {3, 7}, {4, 8}, {2, kMaxPolynomialDegree}}) {
    const PolynomialBasis basis(n, d);
    std::vector<double> values(static_cast<std::size_t>(basis.size()));
    std::vector<double> coefficients(values.size());
    for (auto& c : coefficients)
      c = u(rng);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> x;
      for (int v = 0; v < n; ++v)
        x.push_back(u(rng));
      basis.evaluate(x, values);
      double combined = 0.0;
      double magnitude = 0.0;
      for (int t = 0; t < basis.size(); ++t) {
        double expected = 1.0;
        for (int v = 0; v < n; ++v) {
          expected *= std::pow(x[static_cast<std::size_t>(v)], basis.exponent(t, v));
        }
        EXPECT_NEAR(values[static_cast<std::size_t>(t)], expected,
                    1e-13 * (1 + std::abs(expected)));
        combined += coefficients[static_cast<std::size_t>(t)] * expected;
        magnitude += std::abs(coefficients[static_cast<std::size_t>(t)] * expected);
      }
      EXPECT_NEAR(basis.combine(coefficients, x), combined, 1e-13 * (1 + magnitude))
          << n << " variables, degree " << d;
    }
  }
}

TEST(PolynomialBasis, RejectsOutOfRangeShapes) {
  EXPECT_THROW(PolynomialBasis(0, 2), InputError);
  EXPECT_THROW(PolynomialBasis(5, 2), InputError);
  EXPECT_THROW(PolynomialBasis(2, -1), InputError);
  EXPECT_THROW(PolynomialBasis(2, kMaxPolynomialDegree + 1), InputError);
}

}  // namespace
}  // namespace foothold
