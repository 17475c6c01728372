#include "foothold/robot/leg_id.hpp"

#include <gtest/gtest.h>

#include <set>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

TEST(LegId, NamesRoundTripInLegOrder) {
  const char* expected[] = {"LF", "LM", "LR", "RF", "RM", "RR"};
  for (int leg = 0; leg < kLegCount; ++leg) {
    EXPECT_EQ(legName(leg), expected[leg]);
    EXPECT_EQ(legFromName(expected[leg]), leg);
  }
  EXPECT_EQ(legName(6), "?");
  EXPECT_EQ(legName(-1), "?");
  EXPECT_FALSE(legFromName("lf").has_value());
  EXPECT_FALSE(legFromName("").has_value());
}

TEST(LegId, SidesAndMirrors) {
  for (int leg = 0; leg < kLegCount; ++leg) {
    const int mirror = mirrorLeg(leg);
    EXPECT_NE(isLeftLeg(leg), isLeftLeg(mirror));
    EXPECT_EQ(mirrorLeg(mirror), leg);
    EXPECT_EQ(legName(leg).substr(1), legName(mirror).substr(1));  // same position, other side
    EXPECT_EQ(sideSign(leg), legName(leg)[0] == 'L' ? 1.0 : -1.0);
  }
}

TEST(LegId, TripodsPartitionTheLegsAndAlternateSides) {
  std::set<int> seen;
  for (int group = 0; group < 2; ++group) {
    int left = 0;
    for (int leg : kTripodGroups[static_cast<std::size_t>(group)]) {
      EXPECT_TRUE(seen.insert(leg).second) << "leg " << leg << " in two tripods";
      EXPECT_EQ(tripodGroupOf(leg), group);
      left += isLeftLeg(leg) ? 1 : 0;
      // A tripod never holds two legs at the same position (front, middle, rear).
      for (int other : kTripodGroups[static_cast<std::size_t>(group)]) {
        if (other != leg) {
          EXPECT_NE(legName(leg)[1], legName(other)[1]);
        }
      }
    }
    EXPECT_TRUE(left == 1 || left == 2);
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kLegCount));
  EXPECT_EQ(tripodGroupOf(kLegLF), 0);
  EXPECT_EQ(tripodGroupOf(kLegRM), 0);
  EXPECT_EQ(tripodGroupOf(kLegLR), 0);
}

TEST(LegId, InvalidIndexIsAnInputError) {
  EXPECT_THROW(requireValidLeg(6), InputError);
  EXPECT_THROW(requireValidLeg(-1), InputError);
  EXPECT_NO_THROW(requireValidLeg(0));
  EXPECT_NO_THROW(requireValidLeg(5));
}

}  // namespace
}  // namespace foothold
