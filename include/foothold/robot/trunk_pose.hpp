// Roll, pitch and yaw of a trunk pose, and the few pose functions the
// controller, the simulator and the reports share.
//
// Angles are the z-y-x (yaw, pitch, roll) Tait–Bryan angles of the rotation
// trunk → world: R = Rz(yaw) · Ry(pitch) · Rx(roll). Roll is the rotation
// about the trunk's x (forward) axis, positive lowering the right side; pitch
// about its y (left) axis, positive lowering the nose; yaw the heading, 0
// facing +x, positive turning left. This is what an inclinometer IMU reports
// as roll and pitch.
#pragma once

#include <Eigen/Geometry>

namespace foothold {

/// z-y-x angles of a rotation [rad]: roll, pitch ∈ [−π/2, π/2] for pitch, yaw ∈ (−π, π].
struct RollPitchYaw {
  double roll = 0.0;   ///< about x [rad]
  double pitch = 0.0;  ///< about y [rad]
  double yaw = 0.0;    ///< about z [rad]
};

/// Roll, pitch and yaw of `rotation` (trunk → world).
[[nodiscard]] RollPitchYaw rollPitchYaw(const Eigen::Matrix3d& rotation) noexcept;

/// Rz(yaw) · Ry(pitch) · Rx(roll).
[[nodiscard]] Eigen::Matrix3d rotationFromRollPitchYaw(double roll, double pitch,
                                                       double yaw) noexcept;

/// Pose with position `position` [m] and orientation from roll, pitch, yaw [rad].
[[nodiscard]] Eigen::Isometry3d poseFromRollPitchYaw(const Eigen::Vector3d& position, double roll,
                                                     double pitch, double yaw) noexcept;

/// `angle` wrapped into (−π, π] [rad].
[[nodiscard]] double wrapAngle(double angle) noexcept;

/// Orientation error √(roll² + pitch²) of the paper's Fig. 10 [rad].
[[nodiscard]] double tiltMagnitude(const RollPitchYaw& angles) noexcept;

}  // namespace foothold
