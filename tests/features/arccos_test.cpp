// The private branch-free arccos the K3 loops use, against the long-double
// library arccos.
#include "features/arccos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace foothold::features_detail {
namespace {

constexpr unsigned kSeed = 20100503;
constexpr double kMaxUlps = 2.0;  // measured ≤ 1.2 ulp

// Error of arccos(x) in units in the last place of the exact result.
double ulpError(double x) {
  const long double exact = std::acos(static_cast<long double>(x));
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(rounded, 4.0) - rounded;
  return static_cast<double>(std::abs(static_cast<long double>(arccos(x)) - exact)) / ulp;
}

TEST(Arccos, IsWithinTwoUlpsOverTheWholeRange) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 200000; ++n)
    worst = std::max(worst, ulpError(uniform(rng)));
  // Close to ±1 (K3 near 0 and π, the common case) and to the ±1/2 split.
  for (int e = 1; e <= 52; ++e) {
    const double tiny = std::ldexp(1.0, -e);
    for (double x : {1.0 - tiny, -1.0 + tiny, 0.5 + tiny / 2, 0.5 - tiny / 2, -0.5 + tiny / 2,
                     -0.5 - tiny / 2, tiny, -tiny}) {
      worst = std::max(worst, ulpError(x));
    }
  }
  EXPECT_LE(worst, kMaxUlps);
}

TEST(Arccos, HitsTheEndpointsAndPassesNaN) {
  EXPECT_EQ(arccos(1.0), 0.0);
  EXPECT_EQ(arccos(-1.0), std::acos(-1.0));
  EXPECT_EQ(arccos(0.0), std::acos(0.0));
  EXPECT_EQ(arccos(-0.0), std::acos(0.0));
  EXPECT_TRUE(std::isnan(arccos(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(arccos(1.0 + 1e-15)));
}

}  // namespace
}  // namespace foothold::features_detail
