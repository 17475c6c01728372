#include "foothold/harness/fall_cause.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foothold {
namespace {

FallEvidence fallAt(SimulationStatus status, double time) {
  FallEvidence e;
  e.status = status;
  e.time = time;
  for (int l = 0; l < kLegCount; ++l)
    e.foot_drop[static_cast<std::size_t>(l)] = 0.002;  // standing where sent
  return e;
}

TEST(FallCauseTest, NoFallNoCause) {
  for (SimulationStatus s : {SimulationStatus::kRunning, SimulationStatus::kLeftTerrain}) {
    const FallCause c = classifyFall(fallAt(s, 1.0));
    EXPECT_EQ(c.kind, FallCauseKind::kNone);
    EXPECT_EQ(c.leg, -1);
    EXPECT_TRUE(c.body_part.empty());
  }
}

TEST(FallCauseTest, AFootBelowItsFootholdIsAFootInAGap) {
  FallEvidence e = fallAt(SimulationStatus::kFellTrunkContact, 4.2);
  e.foot_drop[1] = 0.03;          // LM 3 cm below where it was sent
  e.foot_drop[4] = 0.05;          // RM 5 cm below: the deeper one is named
  e.foot_drop[2] = std::nan("");  // LR in the air
  const FallCause c = classifyFall(e);
  EXPECT_EQ(c.kind, FallCauseKind::kFootInGap);
  EXPECT_EQ(c.body_part, "foot");
  EXPECT_EQ(c.leg, 4);
  EXPECT_DOUBLE_EQ(c.time, 4.2);
  EXPECT_NE(c.detail.find("RM 5.0 cm"), std::string::npos) << c.detail;
  // Just under the threshold it is not.
  e.foot_drop[1] = e.foot_drop[4] = 0.0149;
  EXPECT_NE(classifyFall(e).kind, FallCauseKind::kFootInGap);
}

TEST(FallCauseTest, AStanceLegOutOfReachJustBeforeTheFall) {
  FallEvidence e = fallAt(SimulationStatus::kFellTilt, 3.0);
  e.roll = 0.9;
  e.last_out_of_reach[0] = 2.6;
  e.last_out_of_reach[3] = 2.8;  // the latest is named
  const FallCause c = classifyFall(e);
  EXPECT_EQ(c.kind, FallCauseKind::kLegOutOfReach);
  EXPECT_EQ(c.body_part, "leg");
  EXPECT_EQ(c.leg, 3);
  // Long before the fall it does not count: a tilted stance is a tip-over.
  e.last_out_of_reach[0] = 1.0;
  e.last_out_of_reach[3] = 2.4;
  const FallCause tip = classifyFall(e);
  EXPECT_EQ(tip.kind, FallCauseKind::kTipOver);
  EXPECT_EQ(tip.body_part, "trunk");
  EXPECT_EQ(tip.leg, -1);
  EXPECT_NE(tip.detail.find("roll 51.6 deg"), std::string::npos) << tip.detail;
}

TEST(FallCauseTest, TheTrunkLoweredOntoABlockIsTrunkContact) {
  FallEvidence e = fallAt(SimulationStatus::kFellTrunkContact, 2.0);
  e.lowest_underside_point = Eigen::Vector3d(0.41, 0.5, 0.039);
  e.lowest_underside_clearance = -0.001;
  const FallCause c = classifyFall(e);
  EXPECT_EQ(c.kind, FallCauseKind::kTrunkContact);
  EXPECT_EQ(c.body_part, "trunk");
  EXPECT_NE(c.detail.find("(0.410, 0.500, 0.039)"), std::string::npos) << c.detail;
}

TEST(FallCauseTest, FootInGapComesBeforeTheOtherRules) {
  FallEvidence e = fallAt(SimulationStatus::kFellTilt, 5.0);
  e.roll = 1.0;
  e.last_out_of_reach[2] = 4.9;
  e.foot_drop[5] = 0.02;
  EXPECT_EQ(classifyFall(e).kind, FallCauseKind::kFootInGap);
  EXPECT_EQ(classifyFall(e).leg, 5);
}

TEST(FallCauseTest, NamesAreTheFileColumnNames) {
  EXPECT_EQ(toString(FallCauseKind::kFootInGap), "foot_in_gap");
  EXPECT_EQ(toString(FallCauseKind::kLegOutOfReach), "leg_out_of_reach");
  EXPECT_EQ(toString(FallCauseKind::kTipOver), "tip_over");
  EXPECT_EQ(toString(FallCauseKind::kTrunkContact), "trunk_contact");
  EXPECT_EQ(toString(FallCauseKind::kNone), "none");
}

}  // namespace
}  // namespace foothold
