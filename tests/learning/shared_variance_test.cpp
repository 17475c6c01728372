#include "foothold/learning/shared_variance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace foothold {
namespace {

// Means 2 and 6 about 4: MSB = (2·4 + 2·4)/1 = 16, MSW = 4/2 = 2, n0 = 2,
// ICC = 14/18. The others of 1, 3, 5, 7 are 3, 1, 7, 5: r = 12/20.
void expectTheHandComputedCase(const SharedVariance& s) {
  EXPECT_EQ(s.groups, 2u);
  EXPECT_EQ(s.samples, 4u);
  EXPECT_NEAR(s.intraclass_correlation, 7.0 / 9.0, 1e-15);
  EXPECT_NEAR(s.others_correlation, 0.6, 1e-15);
}

TEST(SharedVariance, TwoGroupsOfTwoByHand) {
  const std::vector<double> v{1.0, 3.0, 5.0, 7.0};
  const std::vector<std::size_t> g{10, 10, 20, 20};
  expectTheHandComputedCase(sharedVariance(v, g));
}

TEST(SharedVariance, MembersThatAgreeShareEverything) {
  const std::vector<double> v{0.1, 0.1, 0.1, 0.4, 0.4, 0.4, 0.2, 0.2, 0.2};
  const std::vector<std::size_t> g{0, 0, 0, 1, 1, 1, 2, 2, 2};
  const SharedVariance s = sharedVariance(v, g);
  EXPECT_NEAR(s.intraclass_correlation, 1.0, 1e-12);
  EXPECT_NEAR(s.others_correlation, 1.0, 1e-12);
}

// Property: a common part of variance a² and an own part of variance b²
// give ICC a²/(a² + b²), for balanced and unbalanced groups.
TEST(SharedVariance, RecoversTheCommonFractionOfRandomGroups) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> size(2, 5);
  for (const bool balanced : {true, false}) {
    for (const double common_sd : {0.0, 1.0, std::sqrt(3.0)}) {
      std::vector<double> v;
      std::vector<std::size_t> g;
      for (std::size_t group = 0; group < 20000; ++group) {
        const double common = common_sd * normal(rng);
        const int members = balanced ? 3 : size(rng);
        for (int m = 0; m < members; ++m) {
          v.push_back(0.5 + common + normal(rng));
          g.push_back(group);
        }
      }
      const double expected = common_sd * common_sd / (common_sd * common_sd + 1.0);
      const SharedVariance s = sharedVariance(v, g);
      EXPECT_NEAR(s.intraclass_correlation, expected, 0.02)
          << "common sd " << common_sd << (balanced ? " balanced" : " unbalanced");
      EXPECT_EQ(s.groups, 20000u);
    }
  }
}

TEST(SharedVariance, SingletonsAreLeftOutAndNumberingDoesNotMatter) {
  const std::vector<double> v{1.0, 9.0, 3.0, 5.0, -4.0, 7.0};
  const std::vector<std::size_t> g{3, 99, 3, 1, 42, 1};
  expectTheHandComputedCase(sharedVariance(v, g));
}

TEST(SharedVariance, UndefinedCasesAreNaN) {
  const std::vector<double> one_group{1.0, 2.0, 3.0};
  const std::vector<std::size_t> same{0, 0, 0};
  SharedVariance s = sharedVariance(one_group, same);
  EXPECT_EQ(s.groups, 1u);
  EXPECT_TRUE(std::isnan(s.intraclass_correlation));
  const std::vector<double> equal{2.0, 2.0, 2.0, 2.0};
  const std::vector<std::size_t> two{0, 0, 1, 1};
  s = sharedVariance(equal, two);
  EXPECT_EQ(s.groups, 2u);
  EXPECT_TRUE(std::isnan(s.intraclass_correlation));
  EXPECT_TRUE(std::isnan(s.others_correlation));
  s = sharedVariance(std::vector<double>{}, std::vector<std::size_t>{});
  EXPECT_EQ(s.groups, 0u);
  EXPECT_TRUE(std::isnan(s.intraclass_correlation));
}

TEST(SharedVariance, BadInputThrows) {
  const std::vector<double> v{1.0, 2.0};
  const std::vector<std::size_t> g{0};
  EXPECT_THROW((void)sharedVariance(v, g), std::invalid_argument);
  const std::vector<double> nan{1.0, std::nan("")};
  const std::vector<std::size_t> g2{0, 0};
  EXPECT_THROW((void)sharedVariance(nan, g2), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
