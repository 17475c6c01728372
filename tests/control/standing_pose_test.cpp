#include "foothold/control/standing_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foothold/control/trunk_pose.hpp"
#include "foothold/core/error.hpp"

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
