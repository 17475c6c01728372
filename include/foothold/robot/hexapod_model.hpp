// HexapodModel: the immutable description of a six-legged robot.
//
// Everything that does not change while the robot walks — trunk size and mass,
// where the six legs are mounted, segment lengths, masses and joint limits,
// servo characteristics, foot radius and friction, the nominal stance, and the
// noise figures the simulator reproduces — lives here, validated once at
// construction and read-only afterwards (the Model half of a Pinocchio-style
// Model/Data split; the robot's joint angles and pose are state kept
// elsewhere). The defaults describe Ragno (Belter et al. 2010, §III):
// 2.155 kg, fits in a 33 × 30 cm box, walks with the trunk 15–70 mm above the
// ground, 120 mm being the end of its workspace. configs/ragno.yaml holds the
// same numbers, with a comment on every line; docs/robot.md explains the
// conventions.
//
// Conventions (all SI, angles in radians):
// - Trunk frame: origin at the centre of the trunk box, x forward, y left,
//   z up. Left legs are mounted at y > 0.
// - "Trunk height" means what the paper means: the clearance between the
//   underside of the trunk and flat ground. The trunk origin is then
//   trunk_height + size.z/2 above the ground (trunkOriginHeight).
// - The "foot" of the kinematics is the centre of the spherical foot at the
//   tip of the tibia; on flat ground it is foot.radius above the contact point.
// - All six legs share one geometry (LegParams); each has its own mount.
#pragma once

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/robot/leg_id.hpp"

namespace foothold {

/// Range of one joint angle [rad], inclusive.
struct JointLimits {
  double min = 0.0;  ///< lower limit [rad]
  double max = 0.0;  ///< upper limit [rad]

  [[nodiscard]] constexpr bool contains(double angle) const noexcept {
    return angle >= min && angle <= max;
  }
  [[nodiscard]] constexpr double clamp(double angle) const noexcept {
    return angle < min ? min : (angle > max ? max : angle);
  }
};

/// A joint's position servo, modelled as a proportional controller: the
/// commanded joint speed is gain · (reference − angle), limited to max_speed,
/// driven with at most max_torque. The defaults are those of a hobby servo of
/// Ragno's class (≈ 10 kg·cm, 0.2 s per 60°).
struct ServoParams {
  double gain = 20.0;        ///< commanded speed per radian of error [1/s]
  double max_torque = 1.0;   ///< torque limit [N·m]
  double max_speed = 5.236;  ///< speed limit [rad/s] (300°/s)
};

/// One joint and the segment it moves.
struct JointParams {
  /// Distance from this joint's axis to the next joint's axis along the
  /// segment; for the tibia, to the centre of the foot [m]. Must be > 0.
  double length = 0.0;
  /// Mass of the segment, including the servo that rides on it [kg]. > 0.
  double mass = 0.0;
  JointLimits limits;  ///< allowed angles [rad], min < max, within [−π, π]
  ServoParams servo;   ///< the servo driving this joint
};

/// The spherical foot at the tip of the tibia.
struct FootParams {
  double radius = 0.008;  ///< [m], > 0
  double friction = 0.6;  ///< Coulomb coefficient against the terrain [-], > 0
};

/// Geometry of one leg, shared by all six. Angle zeros and signs
/// (docs/robot.md, leg_kinematics.hpp): coxa 0 = the leg points along its
/// mount yaw, positive = the foot swings forward (+x) on either side; femur
/// 0 = horizontal, positive = up; tibia 0 = straight on from the femur,
/// positive = up. Ragno stands femur up, tibia down (tibia < 0).
struct LegParams {
  /// Coxa: yaw about the trunk z axis at the mount; length is horizontal.
  JointParams coxa{0.040, 0.055, {radiansFromDegrees(-50.0), radiansFromDegrees(50.0)}, {}};
  /// Femur: pitch in the leg's vertical plane.
  JointParams femur{0.070, 0.075, {radiansFromDegrees(-20.0), radiansFromDegrees(100.0)}, {}};
  /// Tibia: pitch relative to the femur; the foot's mass is part of it.
  JointParams tibia{0.110, 0.045, {radiansFromDegrees(-160.0), radiansFromDegrees(-30.0)}, {}};
  FootParams foot;

  /// Joint j of the chain: 0 coxa, 1 femur, 2 tibia.
  [[nodiscard]] const JointParams& joint(int j) const noexcept {
    return j == 0 ? coxa : (j == 1 ? femur : tibia);
  }
  /// Mass of the whole leg [kg].
  [[nodiscard]] double mass() const noexcept { return coxa.mass + femur.mass + tibia.mass; }
};

/// Where a leg is attached to the trunk.
struct LegMount {
  /// Coxa axis position in the trunk frame [m]; y > 0 for left legs, y < 0 for right legs.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Direction the leg points at coxa angle 0, measured from +x towards +y [rad].
  double yaw = 0.0;
};

/// The trunk, a box centred on the trunk frame origin.
struct TrunkParams {
  Eigen::Vector3d size{0.16, 0.08, 0.04};  ///< length (x), width (y), thickness (z) [m], > 0
  double mass = 1.105;                     ///< [kg], > 0; with six legs of 0.175 kg: 2.155 kg
};

/// The posture the gait is built around.
struct StanceParams {
  double trunk_height = 0.04;       ///< default trunk clearance above flat ground [m]
  double min_trunk_height = 0.015;  ///< lowest clearance the controller may choose [m]
  double max_trunk_height = 0.07;   ///< highest clearance the controller may choose [m]
  /// Foot centre (x, y) in the trunk frame for each leg [m]. The foot z follows
  /// from the trunk height: z = −(trunk_height + trunk.size.z/2) + foot.radius.
  /// Every foot must be reachable at min, default and max trunk height.
  std::array<Eigen::Vector2d, kLegCount> feet = {{
      {0.135, 0.110},
      {0.000, 0.140},
      {-0.135, 0.110},
      {0.135, -0.110},
      {0.000, -0.140},
      {-0.135, -0.110},
  }};
};

/// The foot-position error of the real robot, reproduced by the simulator.
struct ServoErrorParams {
  /// Errors smaller than this produce no motion [rad], ≥ 0.
  double dead_band = radiansFromDegrees(0.3);
  /// Standard deviation of zero-mean noise added to each reference angle [rad], ≥ 0.
  double reference_noise = radiansFromDegrees(0.5);
};

/// The inertial measurement unit that measures trunk pitch and roll.
struct ImuParams {
  double angle_noise = radiansFromDegrees(0.5);  ///< std of pitch and roll readings [rad], ≥ 0
};

/// Everything a HexapodModel is built from. Default values: Ragno.
struct HexapodParams {
  std::string name = "ragno";  ///< free text, for reports
  TrunkParams trunk;
  LegParams leg;
  /// Mounts in leg order LF, LM, LR, RF, RM, RR (leg_id.hpp).
  std::array<LegMount, kLegCount> mounts = {{
      {{0.065, 0.040, 0.0}, radiansFromDegrees(45.0)},
      {{0.000, 0.040, 0.0}, radiansFromDegrees(90.0)},
      {{-0.065, 0.040, 0.0}, radiansFromDegrees(135.0)},
      {{0.065, -0.040, 0.0}, radiansFromDegrees(-45.0)},
      {{0.000, -0.040, 0.0}, radiansFromDegrees(-90.0)},
      {{-0.065, -0.040, 0.0}, radiansFromDegrees(-135.0)},
  }};
  StanceParams stance;
  ServoErrorParams servo_error;
  ImuParams imu;
};

/// Validated, immutable robot description. Cheap to copy; thread-safe to share.
class HexapodModel {
 public:
  /// Ragno (HexapodParams defaults).
  HexapodModel();
  /// Validates `params` and keeps them. Throws InputError naming the offending
  /// field by its YAML key (e.g. "leg.femur.length: must be a finite number
  /// > 0, got -0.07").
  /// Mount yaws are normalised to (−π, π].
  explicit HexapodModel(HexapodParams params);

  [[nodiscard]] const HexapodParams& params() const noexcept { return params_; }
  [[nodiscard]] const std::string& name() const noexcept { return params_.name; }
  [[nodiscard]] const TrunkParams& trunk() const noexcept { return params_.trunk; }
  /// The leg geometry shared by all six legs.
  [[nodiscard]] const LegParams& leg() const noexcept { return params_.leg; }
  /// Mount of leg `leg`; throws InputError for an index outside 0..5.
  [[nodiscard]] const LegMount& mount(int leg) const;
  [[nodiscard]] const StanceParams& stance() const noexcept { return params_.stance; }
  [[nodiscard]] const ServoErrorParams& servoError() const noexcept { return params_.servo_error; }
  [[nodiscard]] const ImuParams& imu() const noexcept { return params_.imu; }

  /// Trunk plus six legs [kg].
  [[nodiscard]] double totalMass() const noexcept;
  /// Height of the trunk frame origin above flat ground for a trunk clearance [m].
  [[nodiscard]] double trunkOriginHeight(double trunk_height) const noexcept {
    return trunk_height + 0.5 * params_.trunk.size.z();
  }
  /// Nominal foot centre in the trunk frame at the default trunk height [m].
  [[nodiscard]] Eigen::Vector3d nominalFootInTrunk(int leg) const;
  /// Nominal foot centre in the trunk frame, trunk level at `trunk_height`
  /// clearance over flat ground [m].
  [[nodiscard]] Eigen::Vector3d nominalFootInTrunk(int leg, double trunk_height) const;

 private:
  HexapodParams params_;
};

}  // namespace foothold
