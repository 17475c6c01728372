// The boundary between a walking controller and a robot, simulated or real.
//
// A controller reads RobotSensors and writes RobotCommand, nothing else: it
// never sees the physics engine. The simulator fills RobotSensors after each
// physics step and applies the RobotCommand before the next one (the
// MuJoCo mj_step1 / mj_step2 split, with the controller running in between);
// on a real robot a driver fills the same struct from the servo bus, the IMU
// and the foot switches. All positions are in the world frame (z up), angles
// in radians, the joint order of every leg is [coxa, femur, tibia]
// (leg_kinematics.hpp) and legs are indexed LF, LM, LR, RF, RM, RR.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "foothold/robot/leg_id.hpp"
#include "foothold/robot/leg_kinematics.hpp"

namespace foothold {

/// What the robot's sensors report at one instant.
struct RobotSensors {
  double time = 0.0;  ///< [s] since the start of the run
  /// Estimated trunk pose (trunk frame → world). In simulation: the true
  /// position and yaw, with roll and pitch from the noisy IMU (what a robot
  /// with external position tracking would know).
  Eigen::Isometry3d trunk_pose = Eigen::Isometry3d::Identity();
  double imu_roll = 0.0;   ///< trunk roll about its x axis, from the IMU [rad]
  double imu_pitch = 0.0;  ///< trunk pitch about its y axis, from the IMU [rad]
  /// Measured joint angles of each leg [rad].
  std::array<LegAngles, kLegCount> joint_angles{};
  /// True while the foot touches the ground (foot switch / contact).
  std::array<bool, kLegCount> foot_contact{};
  /// Centre of each foot sphere in the world frame [m] (in simulation: ground truth).
  std::array<Eigen::Vector3d, kLegCount> foot_position{};
};

/// What the controller asks of the servos until the next command.
struct RobotCommand {
  /// Reference angle of every joint [rad]; the servos track them.
  std::array<LegAngles, kLegCount> joint_targets{};
};

}  // namespace foothold
