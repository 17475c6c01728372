#include "foothold/control/kinematic_robot.hpp"

#include <utility>

#include "foothold/robot/trunk_pose.hpp"

namespace foothold {

KinematicRobot::KinematicRobot(const HexapodModel& model, GroundHeight ground, double dt)
    : model_(&model), ground_(std::move(ground)), dt_(dt) {}

const RobotSensors& KinematicRobot::set(const Eigen::Isometry3d& trunk,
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
    // 0.1 mm of tolerance: a foot placed on the ground by inverse kinematics
    // is in contact despite rounding.
    sensors_.foot_contact[ls] =
        foot.z() - model_->leg().foot.radius <= ground_(foot.head<2>()) + 1e-4;
  }
  return sensors_;
}

const RobotSensors& KinematicRobot::step(const WalkingController& controller,
                                         const RobotCommand& command) {
  sensors_.time += dt_;
  return set(controller.commandedTrunkPose(), command.joint_targets);
}

FootContacts KinematicRobot::contacts() const {
  FootContacts c;
  for (std::size_t l = 0; l < kLegCount; ++l) {
    c.in_contact[l] = sensors_.foot_contact[l];
    c.point[l] = sensors_.foot_position[l] - Eigen::Vector3d(0, 0, model_->leg().foot.radius);
    c.sliding_velocity[l].setZero();
  }
  return c;
}

}  // namespace foothold
