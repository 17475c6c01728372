// Leg kinematics of a HexapodModel: forward and inverse, in closed form.
//
// A leg is a coxa yaw joint at its mount (axis parallel to the trunk z axis),
// a horizontal coxa segment, then femur and tibia pitch joints whose axes are
// horizontal and perpendicular to the leg's vertical plane. Angles, per leg
// (LegAngles = [coxa, femur, tibia], radians):
// - coxa: 0 when the leg points along its mount yaw; positive swings the foot
//   forward (towards +x) on both sides, so the leg's heading in the trunk
//   frame is yaw − coxa for a left leg and yaw + coxa for a right leg.
//   Mirror-image legs therefore have equal angles in mirror-image postures.
// - femur: 0 when the femur is horizontal, positive raises the knee.
// - tibia: 0 when the tibia continues the femur in a straight line, positive
//   raises the foot relative to the femur; the tibia's elevation above the
//   horizontal is femur + tibia.
//
// Inverse kinematics: the coxa points the leg plane at the target; the
// remaining two-link planar problem has two solutions, knee-up (tibia < 0:
// the knee above the line from the femur axis to the foot, for a foot
// outward of the femur axis — femur up, tibia down, as an insect or spider
// stands) and knee-down (tibia > 0). Knee-up is the default; Ragno's
// tibia limits exclude knee-down altogether. The leg plane is turned towards
// the target; only when that posture is invalid is the other coxa solution
// tried — the plane turned away, the foot folded in behind the coxa axis,
// which a leg with a long tibia can reach within its limits. None of these
// functions allocates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <string_view>

#include "foothold/robot/hexapod_model.hpp"

namespace foothold {

/// Joint angles of one leg: [coxa, femur, tibia] [rad].
using LegAngles = Eigen::Vector3d;

/// Joint indices into LegAngles.
enum LegJoint : int { kJointCoxa = 0, kJointFemur = 1, kJointTibia = 2 };

/// Angles within this distance outside a limit count as on the limit (and are
/// moved onto it), so a target computed from angles on a limit stays reachable
/// despite rounding [rad].
inline constexpr double kJointLimitTolerance = 1e-9;

/// Why an inverse-kinematics solution failed.
enum class IKStatus : std::uint8_t {
  kOk,               ///< reachable within all joint limits
  kTooFar,           ///< farther from the femur axis than femur + tibia
  kTooClose,         ///< closer to the femur axis than |femur − tibia|
  kCoxaLimit,        ///< the coxa angle needed is outside its limits
  kFemurLimit,       ///< the femur angle needed is outside its limits
  kTibiaLimit,       ///< the tibia angle needed is outside its limits
  kNonFiniteTarget,  ///< the target (or the trunk pose) has a NaN or infinite entry
};

/// Short lower-case name of a status ("ok", "too far", "tibia limit", ...).
[[nodiscard]] std::string_view toString(IKStatus status) noexcept;

/// Which of the two planar solutions to take.
enum class KneeBend : std::uint8_t {
  kUp,    ///< tibia ≤ 0: knee above the femur-axis–foot line (insect posture, default)
  kDown,  ///< tibia ≥ 0: knee below that line
};

/// Options of solveLegIK.
struct IKOptions {
  KneeBend knee = KneeBend::kUp;
  /// When true the returned angles are finite and within limits for every
  /// finite target: a target out of reach is replaced by the nearest point of
  /// the reach annulus in the same direction from the femur axis, then each
  /// joint is clamped to its limits independently (a best effort, not the
  /// closest reachable foot position). The status still says why the exact
  /// target cannot be reached.
  bool clamp_to_limits = false;
};

/// Result of an inverse-kinematics query.
struct IKResult {
  /// True iff the target is reached exactly with every joint within limits.
  bool ok = false;
  /// The solution. When !ok: with clamp_to_limits, the clamped best effort;
  /// without, the exact solution that violates a limit (kXxxLimit), or NaN
  /// when no exact solution exists (kTooFar, kTooClose, kNonFiniteTarget).
  LegAngles angles = LegAngles::Constant(std::numeric_limits<double>::quiet_NaN());
  /// kOk, or the first failure along the chain (reach before coxa, femur, tibia).
  IKStatus reason = IKStatus::kNonFiniteTarget;
  /// Bit j set when joint j (LegJoint) was outside its limits before clamping.
  std::uint8_t joints_out_of_limits = 0;
  /// True when clamp_to_limits changed the target or an angle.
  bool clamped = false;
};

/// Positions along one leg in the trunk frame, and the joint axes, for a set
/// of joint angles: what the simulator needs to place bodies and hinges.
struct LegPose {
  Eigen::Vector3d coxa_joint;   ///< coxa axis at the mount [m]
  Eigen::Vector3d femur_joint;  ///< femur axis, end of the coxa segment [m]
  Eigen::Vector3d tibia_joint;  ///< tibia axis (the knee), end of the femur [m]
  Eigen::Vector3d foot;         ///< centre of the foot, end of the tibia [m]
  /// Unit axis about which a positive coxa angle turns (−z for left legs, +z for right).
  Eigen::Vector3d coxa_axis;
  /// Unit axis about which positive femur and tibia angles turn (horizontal;
  /// radial × z, so a positive rotation raises the distal segment).
  Eigen::Vector3d pitch_axis;
};

/// All joint positions and axes of leg `leg` at `angles` (trunk frame).
/// Throws InputError for a leg index outside 0..5.
[[nodiscard]] LegPose legPose(const HexapodModel& model, int leg, const LegAngles& angles);

/// Foot centre of leg `leg` at `angles`, in the trunk frame [m].
[[nodiscard]] Eigen::Vector3d legFK(const HexapodModel& model, int leg, const LegAngles& angles);

/// Joint angles that put the foot centre of leg `leg` at `foot_in_trunk` [m].
/// Throws InputError for a leg index outside 0..5; every other failure is
/// reported in the result.
[[nodiscard]] IKResult solveLegIK(const HexapodModel& model, int leg,
                                  const Eigen::Vector3d& foot_in_trunk,
                                  const IKOptions& options = {});

/// The foot centre that touches `foothold_in_world` from above: the foothold
/// raised by the foot radius along world z (exact on flat ground, the usual
/// approximation elsewhere) [m].
[[nodiscard]] Eigen::Vector3d footCentreOverFoothold(const HexapodModel& model,
                                                     const Eigen::Vector3d& foothold_in_world);

/// Reachability of a foothold given the trunk pose: transforms the foot
/// centre over `foothold_in_world` into the trunk frame (trunk_in_world maps
/// trunk coordinates to world coordinates; its linear part must be a
/// rotation) and solves the IK for it.
[[nodiscard]] IKResult solveLegIKForFoothold(const HexapodModel& model, int leg,
                                             const Eigen::Isometry3d& trunk_in_world,
                                             const Eigen::Vector3d& foothold_in_world,
                                             const IKOptions& options = {});

/// The reachability predicate of the foothold selector:
/// solveLegIKForFoothold(...).ok with default options.
[[nodiscard]] bool isFootholdReachable(const HexapodModel& model, int leg,
                                       const Eigen::Isometry3d& trunk_in_world,
                                       const Eigen::Vector3d& foothold_in_world);

/// Bit j set when angle j lies outside its limits (by more than kJointLimitTolerance);
/// a NaN angle counts as outside.
[[nodiscard]] std::uint8_t jointsOutOfLimits(const HexapodModel& model, const LegAngles& angles);

/// `angles` with each joint clamped to its limits.
[[nodiscard]] LegAngles clampToJointLimits(const HexapodModel& model, const LegAngles& angles);

}  // namespace foothold
