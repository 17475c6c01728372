#include "foothold/robot/trunk_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace foothold {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(TrunkPoseTest, RollPitchYawRoundTrip) {
  for (double roll : {-1.2, -0.3, 0.0, 0.4, 1.3}) {
    for (double pitch : {-1.4, -0.2, 0.0, 0.5, 1.4}) {
      for (double yaw : {-3.0, -1.0, 0.0, 0.7, 3.1}) {
        const RollPitchYaw a = rollPitchYaw(rotationFromRollPitchYaw(roll, pitch, yaw));
        EXPECT_NEAR(a.roll, roll, 1e-12);
        EXPECT_NEAR(a.pitch, pitch, 1e-12);
        EXPECT_NEAR(a.yaw, yaw, 1e-12);
      }
    }
  }
}

TEST(TrunkPoseTest, SignConventions) {
  // Positive roll lowers the right side (−y goes down), positive pitch lowers the nose.
  const Eigen::Matrix3d roll = rotationFromRollPitchYaw(0.1, 0.0, 0.0);
  EXPECT_LT((roll * Eigen::Vector3d(0, -1, 0)).z(), 0.0);
  const Eigen::Matrix3d pitch = rotationFromRollPitchYaw(0.0, 0.1, 0.0);
  EXPECT_LT((pitch * Eigen::Vector3d(1, 0, 0)).z(), 0.0);
  const Eigen::Matrix3d yaw = rotationFromRollPitchYaw(0.0, 0.0, kPi / 2);
  EXPECT_NEAR((yaw * Eigen::Vector3d(1, 0, 0)).y(), 1.0, 1e-15);
}

TEST(TrunkPoseTest, WrapAngleIntoHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(2 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5), -0.5, 0.0);
}

TEST(TrunkPoseTest, TiltIsTheNormOfRollAndPitch) {
  EXPECT_DOUBLE_EQ(tiltMagnitude({0.3, 0.4, 2.0}), 0.5);
}

}  // namespace
}  // namespace foothold
