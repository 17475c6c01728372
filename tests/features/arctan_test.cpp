// The private branch-free arctan of the descriptors' slope, against the
// long-double library arctan, and lane by lane on a vector as on a double.
#include "features/arctan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace foothold::features_detail {
namespace {

constexpr unsigned kSeed = 20100503;
constexpr double kMaxUlps = 1.0;  // measured 0.94 ulp (glibc's atan: 0.51)

// Error of arctanNonNegative(x) in units in the last place of the exact result.
double ulpError(double x) {
  const long double exact = std::atan(static_cast<long double>(x));
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(rounded, 4.0) - rounded;
  return static_cast<double>(std::abs(static_cast<long double>(arctanNonNegative(x)) - exact)) /
         ulp;
}

TEST(Arctan, IsWithinOneUlpFromZeroToHuge) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> slope(0.0, 4.0);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  double worst = 0.0;
  for (int n = 0; n < 200000; ++n) {
    worst = std::max(worst, ulpError(slope(rng)));
    worst = std::max(worst, ulpError(std::pow(10.0, exponent(rng))));
  }
  // Either side of the two range reductions.
  for (int e = 1; e <= 52; ++e) {
    const double tiny = std::ldexp(1.0, -e);
    for (double x : {2.41421356237309504880 * (1 + tiny), 2.41421356237309504880 * (1 - tiny),
                     0.66 * (1 + tiny), 0.66 * (1 - tiny), tiny, 1.0 + tiny, 1.0 - tiny}) {
      worst = std::max(worst, ulpError(x));
    }
  }
  EXPECT_LE(worst, kMaxUlps);
}

TEST(Arctan, HitsZeroAndTheRightAngleAndPassesNaN) {
  EXPECT_EQ(arctanNonNegative(0.0), 0.0);
  EXPECT_EQ(arctanNonNegative(std::numeric_limits<double>::denorm_min()),
            std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(arctanNonNegative(std::numeric_limits<double>::infinity()),
            std::atan(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(arctanNonNegative(1e300), std::atan(1e300));
  EXPECT_EQ(arctanNonNegative(1.0), std::atan(1.0));
  EXPECT_TRUE(std::isnan(arctanNonNegative(std::numeric_limits<double>::quiet_NaN())));
}

// The block kernels call it on GCC vectors, computeDescriptors on doubles:
// the two must agree bit for bit.
typedef double Pair __attribute__((vector_size(16)));

TEST(Arctan, GivesEachLaneOfAVectorWhatItGivesADouble) {
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> slope(0.0, 6.0);
  for (int n = 0; n < 10000; ++n) {
    const Pair x = {slope(rng), n % 7 == 0 ? std::numeric_limits<double>::infinity() : slope(rng)};
    const Pair y = arctanNonNegative(x);
    for (int l = 0; l < 2; ++l)
      ASSERT_EQ(y[l], arctanNonNegative(x[l])) << x[l];
  }
}

}  // namespace
}  // namespace foothold::features_detail
