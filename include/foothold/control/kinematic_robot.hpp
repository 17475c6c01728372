// A kinematic stand-in for a robot, for running a walking controller without
// physics (tests, examples, a dry run of a robot program): the servos reach
// their targets, the trunk is where the controller commands it, and a foot is
// in contact when its sphere reaches the ground. It sits where a real robot's
// drivers sit, behind RobotSensors and RobotCommand (robot_io.hpp).
//
// A kinematic foot neither slides nor sinks: stances measured on it have no
// slip, and the contact point is the bottom of the foot sphere.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>

#include "foothold/control/stance_recorder.hpp"
#include "foothold/control/walking_controller.hpp"
#include "foothold/robot/hexapod_model.hpp"
#include "foothold/robot/leg_kinematics.hpp"
#include "foothold/robot/robot_io.hpp"

namespace foothold {

/// Ground height at (x, y) [m].
using GroundHeight = std::function<double(const Eigen::Vector2d&)>;

class KinematicRobot {
 public:
  /// `dt`: the control period step() advances the clock by [s]. The model
  /// must outlive the robot.
  KinematicRobot(const HexapodModel& model, GroundHeight ground, double dt = 0.001);

  /// Sensors for a trunk at `trunk` with joint angles `joints`.
  const RobotSensors& set(const Eigen::Isometry3d& trunk,
                          const std::array<LegAngles, kLegCount>& joints);
  /// Advances the clock by dt and applies the controller's command and trunk pose.
  const RobotSensors& step(const WalkingController& controller, const RobotCommand& command);

  [[nodiscard]] const RobotSensors& sensors() const noexcept { return sensors_; }
  /// Where each foot touches the ground: the bottom of its sphere, no sliding.
  [[nodiscard]] FootContacts contacts() const;
  [[nodiscard]] double timeStep() const noexcept { return dt_; }

 private:
  const HexapodModel* model_;
  GroundHeight ground_;
  double dt_;
  RobotSensors sensors_;
};

}  // namespace foothold
