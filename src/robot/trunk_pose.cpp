#include "foothold/robot/trunk_pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace foothold {

RollPitchYaw rollPitchYaw(const Eigen::Matrix3d& r) noexcept {
  RollPitchYaw a;
  a.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  a.roll = std::atan2(r(2, 1), r(2, 2));
  a.yaw = std::atan2(r(1, 0), r(0, 0));
  return a;
}

Eigen::Matrix3d rotationFromRollPitchYaw(double roll, double pitch, double yaw) noexcept {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d poseFromRollPitchYaw(const Eigen::Vector3d& position, double roll, double pitch,
                                       double yaw) noexcept {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotationFromRollPitchYaw(roll, pitch, yaw);
  pose.translation() = position;
  return pose;
}

double wrapAngle(double angle) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle, kTwoPi);  // [−π, π]
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

double tiltMagnitude(const RollPitchYaw& a) noexcept {
  return std::hypot(a.roll, a.pitch);
}

}  // namespace foothold
