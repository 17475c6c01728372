#include "foothold/core/first_repeat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace foothold {
namespace {

TEST(FirstRepeat, FindsTheFirstItemEqualToAnEarlierOne) {
  const std::vector<std::string> none{"pits", "stairs", "rough"};
  EXPECT_EQ(firstRepeat(none).again, none.size());
  EXPECT_EQ(firstRepeat(std::vector<int>{}).again, 0U);
  const std::vector<int> twice{4, 7, 9, 7, 4};
  const RepeatedItem r = firstRepeat(twice);
  EXPECT_EQ(r.first, 1U);  // 7 at 3 repeats 7 at 1 before 4 at 4 repeats 4 at 0
  EXPECT_EQ(r.again, 3U);
}

TEST(FirstRepeat, UsesTheGivenEquality) {
  const std::vector<double> yaws{0.0, 90.0, 360.0};
  EXPECT_EQ(firstRepeat(yaws).again, yaws.size());
  const RepeatedItem r = firstRepeat(
      yaws, [](double a, double b) { return std::fmod(a, 360.0) == std::fmod(b, 360.0); });
  EXPECT_EQ(r.first, 0U);
  EXPECT_EQ(r.again, 2U);
}

}  // namespace
}  // namespace foothold
