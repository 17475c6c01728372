// A kinematic stand-in for a robot, for testing the controller without
// physics: the servos are perfect (joint angles = targets), the trunk is
// where the controller commands it, and a foot touches the ground when its
// sphere reaches the ground function.
#pragma once

#include <functional>

#include "foothold/control/robot_io.hpp"
#include "foothold/control/trunk_pose.hpp"
#include "foothold/control/walking_controller.hpp"
#include "foothold/robot/leg_kinematics.hpp"

namespace foothold::test {

/// Ground height at (x, y) [m].
using Ground = std::function<double(const Eigen::Vector2d&)>;

class KinematicRobot {
 public:
  KinematicRobot(const HexapodModel& model, Ground ground, double dt = 0.001)
      : model_(&model), ground_(std::move(ground)), dt_(dt) {}

  /// Sensors for a trunk at `trunk` with joint angles `joints`.
  const RobotSensors& set(const Eigen::Isometry3d& trunk,
                          const std::array<LegAngles, kLegCount>& joints) {
    sensors_.trunk_pose = trunk;
    const RollPitchYaw rpy = rollPitchYaw(trunk.linear());
    sensors_.imu_roll = rpy.roll;
    sensors_.imu_pitch = rpy.pitch;
    sensors_.joint_angles = joints;
    for (int l = 0; l < kLegCount; ++l) {
      const auto ls = static_cast<std::size_t>(l);
      const Eigen::Vector3d foot = trunk * legFK(*model_, l, joints[ls]);
      sensors_.foot_position[ls] = foot;
      sensors_.foot_contact[ls] =
          foot.z() - model_->leg().foot.radius <= ground_(foot.head<2>()) + 1e-4;
    }
    return sensors_;
  }

  /// Advances the clock and applies the controller's command and trunk pose.
  const RobotSensors& step(const WalkingController& controller, const RobotCommand& command) {
    sensors_.time += dt_;
    return set(controller.commandedTrunkPose(), command.joint_targets);
  }

  [[nodiscard]] const RobotSensors& sensors() const noexcept { return sensors_; }

 private:
  const HexapodModel* model_;
  Ground ground_;
  double dt_;
  RobotSensors sensors_;
};

}  // namespace foothold::test
