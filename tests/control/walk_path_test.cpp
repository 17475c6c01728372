#include "foothold/control/walk_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

TEST(WalkPathTest, ParsesThePapersPath) {
  const auto path = parseWalkPath("forward 0.5; left 0.06; turn 45; forward 0.1");
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0].kind, PathSegment::Kind::kForward);
  EXPECT_DOUBLE_EQ(path[0].amount, 0.5);
  EXPECT_EQ(path[1].kind, PathSegment::Kind::kLateral);
  EXPECT_DOUBLE_EQ(path[1].amount, 0.06);
  EXPECT_EQ(path[2].kind, PathSegment::Kind::kTurn);
  EXPECT_NEAR(path[2].amount, 45.0 * kRadiansPerDegree, 1e-15);
  EXPECT_DOUBLE_EQ(path[3].amount, 0.1);
  EXPECT_NEAR(totalTurn(path), 45.0 * kRadiansPerDegree, 1e-15);
}

TEST(WalkPathTest, BackRightAndNegativeTurnsAreTheOtherWay) {
  const auto path = parseWalkPath("  back 0.2 ;right 0.03; turn -30;");
  ASSERT_EQ(path.size(), 3u);
  EXPECT_DOUBLE_EQ(path[0].amount, -0.2);
  EXPECT_EQ(path[1].kind, PathSegment::Kind::kLateral);
  EXPECT_DOUBLE_EQ(path[1].amount, -0.03);
  EXPECT_NEAR(path[2].amount, -30.0 * kRadiansPerDegree, 1e-15);
}

void expectError(const std::string& text, const std::string& fragment) {
  try {
    (void)parseWalkPath(text);
    FAIL() << "no error for '" << text << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(WalkPathTest, RejectsMalformedSegments) {
  expectError("", "no segment");
  expectError(" ; ;", "no segment");
  expectError("walk 0.5", "unknown verb 'walk'");
  expectError("forward", "expected a verb and a number");
  expectError("forward 0.5 m", "not a single finite number");
  expectError("forward abc", "not a single finite number");
  expectError("forward -0.5", "must be >= 0");
  expectError("turn inf", "not a single finite number");
  expectError("forward 0.5, left 0.06", "not a single finite number");
}

TEST(WalkPathTest, PlanCutsSegmentsIntoEqualStepsWithinTheLimits) {
  GaitParams gait;
  gait.step_length = 0.04;
  gait.lateral_step_length = 0.03;
  gait.turn_step = 8.0 * kRadiansPerDegree;
  const auto steps =
      planBodySteps(parseWalkPath("forward 0.5; left 0.06; turn 45; back 0.08"), gait);
  // 0.5 / 0.04 = 12.5 → 13; 0.06 / 0.03 = 2; 45 / 8 → 6; 0.08 / 0.04 = 2 exactly.
  ASSERT_EQ(steps.size(), 13u + 2u + 6u + 2u);
  double x = 0.0, y = 0.0, yaw = 0.0;
  for (const BodyStep& s : steps) {
    EXPECT_LE(std::abs(s.dx), gait.step_length + 1e-15);
    EXPECT_LE(std::abs(s.dy), gait.lateral_step_length + 1e-15);
    EXPECT_LE(std::abs(s.dyaw), gait.turn_step + 1e-15);
    x += s.dx;
    y += s.dy;
    yaw += s.dyaw;
  }
  EXPECT_NEAR(x, 0.5 - 0.08, 1e-12);
  EXPECT_NEAR(y, 0.06, 1e-12);
  EXPECT_NEAR(yaw, 45.0 * kRadiansPerDegree, 1e-12);
  EXPECT_NEAR(steps[0].dx, 0.5 / 13, 1e-15);
  EXPECT_TRUE(planBodySteps(parseWalkPath("forward 0"), gait).empty());
}

// Found by fuzzing (tests/fuzz/corpus/fuzz_walk_path/turn_1e20): the step
// count of a huge segment overflowed an int and the walk turned by 1e20° in
// one step.
TEST(WalkPathTest, APathOfMoreThanTheMostBodyStepsIsRefusedNotWrapped) {
  const GaitParams gait;
  try {
    (void)planBodySteps(parseWalkPath("forward 0.3; turn 99999999999999999930; left 0.1"), gait);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the turn of 1e+20 deg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 100000"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)planBodySteps(parseWalkPath("forward 1e300"), gait), InputError);
  // Segments that fit alone but not together.
  const double half = 0.6 * static_cast<double>(kMaxBodySteps) * gait.step_length;
  EXPECT_THROW((void)planBodySteps(parseWalkPath("forward " + std::to_string(half) + "; back " +
                                                 std::to_string(half)),
                                   gait),
               InputError);
  EXPECT_EQ(planBodySteps(parseWalkPath("forward " + std::to_string(half)), gait).size(),
            static_cast<std::size_t>(std::ceil(half / gait.step_length - 1e-9)));
}

}  // namespace
}  // namespace foothold
