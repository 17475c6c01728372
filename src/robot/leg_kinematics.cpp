#include "foothold/robot/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace foothold {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Below this horizontal distance from the coxa axis [m] the target is on
/// the axis, the heading is undefined, and the coxa keeps its zero angle.
constexpr double kOnAxisDistance = 1e-12;

/// Slack on the law-of-cosines term so that targets exactly at full
/// extension or full fold are not rejected by rounding.
constexpr double kCosineSlack = 1e-12;

double wrapAngle(double angle) noexcept {
  double wrapped = std::remainder(angle, kTwoPi);
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  return wrapped;
}

Eigen::Vector3d radialDirection(double heading) noexcept {
  return {std::cos(heading), std::sin(heading), 0.0};
}

/// Heading of the leg plane in the trunk frame for a coxa angle.
double legHeading(const HexapodModel& model, int leg, double coxa) noexcept {
  return model.params().mounts[static_cast<std::size_t>(leg)].yaw - sideSign(leg) * coxa;
}

bool withinLimit(const JointLimits& limits, double angle) noexcept {
  return angle >= limits.min - kJointLimitTolerance && angle <= limits.max + kJointLimitTolerance;
}

IKStatus limitStatus(int joint) noexcept {
  switch (joint) {
    case kJointCoxa:
      return IKStatus::kCoxaLimit;
    case kJointFemur:
      return IKStatus::kFemurLimit;
    default:
      return IKStatus::kTibiaLimit;
  }
}

}  // namespace

std::string_view toString(IKStatus status) noexcept {
  switch (status) {
    case IKStatus::kOk:
      return "ok";
    case IKStatus::kTooFar:
      return "too far";
    case IKStatus::kTooClose:
      return "too close";
    case IKStatus::kCoxaLimit:
      return "coxa limit";
    case IKStatus::kFemurLimit:
      return "femur limit";
    case IKStatus::kTibiaLimit:
      return "tibia limit";
    case IKStatus::kNonFiniteTarget:
      return "non-finite target";
  }
  return "unknown";
}

LegPose legPose(const HexapodModel& model, int leg, const LegAngles& angles) {
  requireValidLeg(leg);
  const LegParams& geometry = model.leg();
  const Eigen::Vector3d radial = radialDirection(legHeading(model, leg, angles[kJointCoxa]));
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double femur_elevation = angles[kJointFemur];
  const double tibia_elevation = angles[kJointFemur] + angles[kJointTibia];

  LegPose pose;
  pose.coxa_joint = model.params().mounts[static_cast<std::size_t>(leg)].position;
  pose.femur_joint = pose.coxa_joint + geometry.coxa.length * radial;
  pose.tibia_joint =
      pose.femur_joint +
      geometry.femur.length * (std::cos(femur_elevation) * radial + std::sin(femur_elevation) * up);
  pose.foot = pose.tibia_joint + geometry.tibia.length * (std::cos(tibia_elevation) * radial +
                                                          std::sin(tibia_elevation) * up);
  pose.coxa_axis = -sideSign(leg) * up;
  pose.pitch_axis = radial.cross(up);
  return pose;
}

Eigen::Vector3d legFK(const HexapodModel& model, int leg, const LegAngles& angles) {
  requireValidLeg(leg);
  const LegParams& geometry = model.leg();
  const double femur_elevation = angles[kJointFemur];
  const double tibia_elevation = angles[kJointFemur] + angles[kJointTibia];
  // Radial and vertical offsets of the foot from the mount in the leg plane.
  const double radial_offset = geometry.coxa.length +
                               geometry.femur.length * std::cos(femur_elevation) +
                               geometry.tibia.length * std::cos(tibia_elevation);
  const double vertical_offset = geometry.femur.length * std::sin(femur_elevation) +
                                 geometry.tibia.length * std::sin(tibia_elevation);
  const Eigen::Vector3d radial = radialDirection(legHeading(model, leg, angles[kJointCoxa]));
  return model.params().mounts[static_cast<std::size_t>(leg)].position + radial_offset * radial +
         vertical_offset * Eigen::Vector3d::UnitZ();
}

namespace {

/// IK with the leg plane at `heading` (trunk frame) and the target at
/// `radial` metres from the coxa axis along it (negative: behind the axis)
/// and `vertical` metres above the mount.
IKResult solveInLegPlane(const HexapodModel& model, int leg, double heading, double radial,
                         double vertical, const IKOptions& options) noexcept {
  const LegMount& mount = model.params().mounts[static_cast<std::size_t>(leg)];
  const LegParams& geometry = model.leg();
  const double femur_length = geometry.femur.length;
  const double tibia_length = geometry.tibia.length;
  IKResult result;
  result.reason = IKStatus::kOk;
  const double coxa = sideSign(leg) * wrapAngle(mount.yaw - heading);

  // Two-link planar problem, coordinates relative to the femur axis.
  const double planar_x = radial - geometry.coxa.length;
  double cosine = (planar_x * planar_x + vertical * vertical - femur_length * femur_length -
                   tibia_length * tibia_length) /
                  (2.0 * femur_length * tibia_length);
  if (cosine > 1.0 + kCosineSlack || cosine < -1.0 - kCosineSlack) {
    result.reason = cosine > 1.0 ? IKStatus::kTooFar : IKStatus::kTooClose;
    if (!options.clamp_to_limits) return result;
    result.clamped = true;
  }
  cosine = std::clamp(cosine, -1.0, 1.0);
  const double knee_sign = options.knee == KneeBend::kUp ? -1.0 : 1.0;
  const double tibia = knee_sign * std::acos(cosine);
  const double femur = wrapAngle(
      std::atan2(vertical, planar_x) -
      std::atan2(tibia_length * std::sin(tibia), femur_length + tibia_length * std::cos(tibia)));
  result.angles = LegAngles(coxa, femur, tibia);

  // Joint limits: snap rounding-level excursions onto the limit, report the rest.
  for (int joint = 0; joint < 3; ++joint) {
    const JointLimits& limits = geometry.joint(joint).limits;
    double& angle = result.angles[joint];
    if (withinLimit(limits, angle)) {
      angle = limits.clamp(angle);
      continue;
    }
    result.joints_out_of_limits |= static_cast<std::uint8_t>(1u << joint);
    if (result.reason == IKStatus::kOk) result.reason = limitStatus(joint);
    if (options.clamp_to_limits) {
      angle = limits.clamp(angle);
      result.clamped = true;
    }
  }
  result.ok = result.reason == IKStatus::kOk;
  return result;
}

}  // namespace

IKResult solveLegIK(const HexapodModel& model, int leg, const Eigen::Vector3d& foot_in_trunk,
                    const IKOptions& options) {
  requireValidLeg(leg);
  if (!foot_in_trunk.allFinite()) {
    IKResult result;
    result.reason = IKStatus::kNonFiniteTarget;
    return result;
  }
  const LegMount& mount = model.params().mounts[static_cast<std::size_t>(leg)];
  const Eigen::Vector3d offset = foot_in_trunk - mount.position;
  const double horizontal = std::hypot(offset.x(), offset.y());
  const double heading =
      horizontal > kOnAxisDistance ? std::atan2(offset.y(), offset.x()) : mount.yaw;

  // First choice: the leg plane turned towards the target.
  const IKResult towards = solveInLegPlane(model, leg, heading, horizontal, offset.z(), options);
  if (towards.ok) return towards;
  // A foot folded in behind the coxa axis is reached with the leg plane
  // turned away from it; take that only if it is a valid solution.
  const IKResult away =
      solveInLegPlane(model, leg, heading + std::numbers::pi, -horizontal, offset.z(), options);
  return away.ok ? away : towards;
}

Eigen::Vector3d footCentreOverFoothold(const HexapodModel& model,
                                       const Eigen::Vector3d& foothold_in_world) {
  return foothold_in_world + model.leg().foot.radius * Eigen::Vector3d::UnitZ();
}

IKResult solveLegIKForFoothold(const HexapodModel& model, int leg,
                               const Eigen::Isometry3d& trunk_in_world,
                               const Eigen::Vector3d& foothold_in_world, const IKOptions& options) {
  requireValidLeg(leg);
  if (!trunk_in_world.matrix().allFinite()) {
    IKResult result;
    result.reason = IKStatus::kNonFiniteTarget;
    return result;
  }
  const Eigen::Vector3d foot_in_world = footCentreOverFoothold(model, foothold_in_world);
  const Eigen::Vector3d foot_in_trunk =
      trunk_in_world.linear().transpose() * (foot_in_world - trunk_in_world.translation());
  return solveLegIK(model, leg, foot_in_trunk, options);
}

bool isFootholdReachable(const HexapodModel& model, int leg,
                         const Eigen::Isometry3d& trunk_in_world,
                         const Eigen::Vector3d& foothold_in_world) {
  return solveLegIKForFoothold(model, leg, trunk_in_world, foothold_in_world).ok;
}

std::uint8_t jointsOutOfLimits(const HexapodModel& model, const LegAngles& angles) {
  std::uint8_t bits = 0;
  for (int joint = 0; joint < 3; ++joint) {
    if (!withinLimit(model.leg().joint(joint).limits, angles[joint])) {
      bits |= static_cast<std::uint8_t>(1u << joint);
    }
  }
  return bits;
}

LegAngles clampToJointLimits(const HexapodModel& model, const LegAngles& angles) {
  LegAngles clamped;
  for (int joint = 0; joint < 3; ++joint) {
    clamped[joint] = model.leg().joint(joint).limits.clamp(angles[joint]);
  }
  return clamped;
}

}  // namespace foothold
