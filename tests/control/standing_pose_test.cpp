#include "foothold/control/standing_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "foothold/control/planner_foothold_source.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/trunk_pose.hpp"
#include "foothold/selection/baseline_planners.hpp"

namespace foothold {
namespace {

TEST(StandingPoseTest, FeetStandOnUnevenGroundAtTheNominalStance) {
  const HexapodModel model;
  const TerrainHeightFunction ground = [](const Eigen::Vector2d& xy) {
    return 0.01 * std::sin(20.0 * xy.x()) + 0.005 * xy.y();
  };
  const double yaw = 0.6;
  const StandingPose pose = standingPose(model, ground, {0.4, 0.2}, yaw, 0.05, 0.002);
  double mean_z = 0.0;
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const Eigen::Vector3d& hold = pose.footholds[ls];
    EXPECT_NEAR(hold.z(), ground(hold.head<2>()), 1e-15);
    mean_z += hold.z() / kLegCount;
    // The foot sphere stands on the foothold, lifted by the drop.
    const Eigen::Vector3d foot = pose.trunk_pose * legFK(model, l, pose.joints[ls]);
    EXPECT_NEAR((foot - (hold + Eigen::Vector3d(0, 0, model.leg().foot.radius + 0.002))).norm(),
                0.0, 1e-9);
    // At the nominal stance position in the trunk frame.
    const Eigen::Vector3d in_trunk = pose.trunk_pose.inverse() * foot;
    EXPECT_NEAR((in_trunk.head<2>() - model.stance().feet[ls]).norm(), 0.0, 1e-9);
  }
  const RollPitchYaw rpy = rollPitchYaw(pose.trunk_pose.linear());
  EXPECT_NEAR(rpy.yaw, yaw, 1e-12);
  EXPECT_NEAR(rpy.roll, 0.0, 1e-12);
  EXPECT_NEAR(pose.trunk_pose.translation().z(), mean_z + model.trunkOriginHeight(0.05) + 0.002,
              1e-12);
}

TEST(StandingPoseTest, FailsClearlyWhenTheGroundIsOutOfReachOrUnknown) {
  const HexapodModel model;
  const TerrainHeightFunction cliff = [](const Eigen::Vector2d& xy) {
    return xy.x() > 0.0 ? 0.0 : -0.5;
  };
  EXPECT_THROW((void)standingPose(model, cliff, {0.0, 0.0}, 0.0, 0.04), InputError);
  const TerrainHeightFunction unknown = [](const Eigen::Vector2d&) { return std::nan(""); };
  EXPECT_THROW((void)standingPose(model, unknown, {0.0, 0.0}, 0.0, 0.04), InputError);
}

}  // namespace
}  // namespace foothold

namespace foothold {
namespace {

// A 1 m × 1 m grid of 5 mm cells with cell (0, 0) at the origin, flat at 0.
HeightGrid flatGround() {
  GridGeometry g;
  g.rows = 201;
  g.cols = 201;
  g.resolution = 0.005;
  g.origin = Eigen::Vector2d::Zero();
  return HeightGrid(g, 0.0);
}

// Sets every cell whose centre lies in [x0, x1] × [y0, y1] to z.
void setBox(HeightGrid& grid, double x0, double x1, double y0, double y1, double z) {
  const GridGeometry& g = grid.geometry();
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d c = cellCentre(g, {i, j});
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) grid(i, j) = z;
    }
  }
}

// The feet stand where the pose says, on the footholds.
void expectFeetOnFootholds(const HexapodModel& model, const StandingPose& pose, double drop) {
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const Eigen::Vector3d foot = pose.trunk_pose * legFK(model, l, pose.joints[ls]);
    EXPECT_NEAR(
        (foot - (pose.footholds[ls] + Eigen::Vector3d(0, 0, model.leg().foot.radius + drop)))
            .norm(),
        0.0, 1e-9)
        << legName(l);
  }
}

TEST(ChooseStandingPoseTest, OnFlatGroundItIsTheNominalStance) {
  const HexapodModel model;
  const GaitParams gait;
  const HeightGrid ground = flatGround();
  NominalPlanner planner;
  PlannerFootholdSource source(model, planner, ground);
  StartAreaParams area;
  area.drop = 0.001;
  const StandingPose pose = chooseStandingPose(model, gait, source, {0.5, 0.5}, 0.0, area);
  EXPECT_NEAR((pose.trunk_pose.translation().head<2>() - Eigen::Vector2d(0.5, 0.5)).norm(), 0.0,
              1e-12);
  EXPECT_NEAR(pose.trunk_height, model.stance().trunk_height, 1e-12);
  EXPECT_NEAR(pose.trunk_pose.translation().z(),
              model.trunkOriginHeight(model.stance().trunk_height) + 0.001, 1e-12);
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    // The nominal foothold is the cell centre nearest the nominal stance point.
    const Eigen::Vector2d nominal =
        Eigen::Vector2d(0.5, 0.5) + model.nominalFootInTrunk(l, pose.trunk_height).head<2>();
    EXPECT_LE((pose.footholds[ls].head<2>() - nominal).norm(), 0.0036) << legName(l);
    EXPECT_TRUE(pose.choices[ls].found);
  }
  expectFeetOnFootholds(model, pose, 0.001);
}

TEST(ChooseStandingPoseTest, TheHeuristicKeepsAFootOutOfATrenchUnderItsNominalFoothold) {
  const HexapodModel model;
  const GaitParams gait;
  HeightGrid ground = flatGround();
  // A 2 cm wide, 6 cm deep trench across the nominal footholds of LF and RF
  // (a gap between stepping stones).
  const Eigen::Vector2d start(0.5, 0.5);
  const Eigen::Vector2d lf = start + model.nominalFootInTrunk(0, 0.04).head<2>();
  setBox(ground, lf.x() - 0.01, lf.x() + 0.01, 0.0, 1.0, -0.06);
  HeuristicPlanner heuristic;
  PlannerFootholdSource source(model, heuristic, ground);
  const StandingPose pose = chooseStandingPose(model, gait, source, start, 0.0);
  for (int l = 0; l < kLegCount; ++l) {
    EXPECT_NEAR(pose.footholds[static_cast<std::size_t>(l)].z(), 0.0, 1e-12) << legName(l);
  }
  expectFeetOnFootholds(model, pose, StartAreaParams{}.drop);
  // The nominal planner stands in it: the trench is a foothold like any other.
  NominalPlanner nominal;
  PlannerFootholdSource nominal_source(model, nominal, ground);
  const StandingPose in_trench = chooseStandingPose(model, gait, nominal_source, start, 0.0);
  EXPECT_NEAR(in_trench.footholds[0].z(), -0.06, 1e-12);
}

TEST(ChooseStandingPoseTest, TheTrunkStandsClearOfABlockUnderIt) {
  const HexapodModel model;
  const GaitParams gait;  // 3 cm terrain clearance
  HeightGrid ground = flatGround();
  setBox(ground, 0.45, 0.55, 0.47, 0.53, 0.035);  // 3.5 cm block under the trunk
  NominalPlanner planner;
  PlannerFootholdSource source(model, planner, ground);
  const StandingPose pose = chooseStandingPose(model, gait, source, {0.5, 0.5}, 0.0);
  const double underside =
      pose.trunk_pose.translation().z() - StartAreaParams{}.drop - 0.5 * model.trunk().size.z();
  EXPECT_NEAR(underside, 0.035 + gait.trunk_terrain_clearance, 1e-9);
  expectFeetOnFootholds(model, pose, StartAreaParams{}.drop);
}

TEST(ChooseStandingPoseTest, MovesWithinTheStartAreaWhenTheStartItselfHasNoPose) {
  const HexapodModel model;
  const GaitParams gait;
  HeightGrid ground = flatGround();
  // A 3 cm wide post, 9 cm high, right under the requested trunk centre.
  setBox(ground, 0.485, 0.515, 0.485, 0.515, 0.09);
  NominalPlanner planner;
  PlannerFootholdSource source(model, planner, ground);
  const StandingPose pose = chooseStandingPose(model, gait, source, {0.5, 0.5}, 0.0);
  const Eigen::Vector2d stood = pose.trunk_pose.translation().head<2>();
  EXPECT_GT((stood - Eigen::Vector2d(0.5, 0.5)).norm(), 0.01);
  EXPECT_LE((stood - Eigen::Vector2d(0.5, 0.5)).norm(), StartAreaParams{}.radius + 1e-12);
  expectFeetOnFootholds(model, pose, StartAreaParams{}.drop);
}

TEST(ChooseStandingPoseTest, SaysWhyWhenNoPoseExists) {
  const HexapodModel model;
  const GaitParams gait;
  HeightGrid ground = flatGround();
  setBox(ground, 0.3, 0.7, 0.4, 0.6, 0.12);  // a plinth taller than any clearance
  NominalPlanner planner;
  PlannerFootholdSource source(model, planner, ground);
  try {
    (void)chooseStandingPose(model, gait, source, {0.5, 0.5}, 0.0);
    FAIL() << "expected StartPoseError";
  } catch (const StartPoseError& e) {
    EXPECT_NE(std::string(e.what()).find("trunk would touch the terrain"), std::string::npos)
        << e.what();
  }
  HeightGrid unknown = flatGround();
  setBox(unknown, 0.0, 1.0, 0.0, 1.0, std::nan(""));
  PlannerFootholdSource unknown_source(model, planner, unknown);
  try {
    (void)chooseStandingPose(model, gait, unknown_source, {0.5, 0.5}, 0.0);
    FAIL() << "expected StartPoseError";
  } catch (const StartPoseError& e) {
    EXPECT_NE(std::string(e.what()).find("no terrain under leg"), std::string::npos) << e.what();
  }
  StartAreaParams bad;
  bad.step = 0.0;
  EXPECT_THROW((void)chooseStandingPose(model, gait, source, {0.5, 0.5}, 0.0, bad), InputError);
}

}  // namespace
}  // namespace foothold
