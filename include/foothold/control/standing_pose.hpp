// Where to put a robot so that it stands on uneven ground: the start
// posture of a walk.
//
// standingPose puts each foot on the terrain at its nominal stance (x, y)
// under a level trunk at the requested (x, y, yaw) and clearance; the trunk
// height is the clearance above the mean of the six foot contact heights.
//
// chooseStandingPose is the start on any ground: it chooses the six
// footholds with a FootholdSource (the run's planner) around the nominal
// stance, as every later step does, and sets the trunk height by the same
// body height rule as walking (trunk_clearance.hpp): the clearance over the
// footholds, and the underside clear of the terrain under the trunk. When
// no pose exists at the requested place it tries trunk clearances within
// the robot's range and places within a small start area, nearest first;
// when no place has six acceptable footholds, a leg without one stands on
// its nominal foothold (as a step that is not achievable does). Only when
// no pose stands at all — a foot cannot reach the ground, or the trunk
// would touch it — does it fail, saying why.
//
// The joint angles come from the inverse kinematics. `drop` lifts the whole
// robot so that it starts just above the ground and settles onto it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>

#include "foothold/control/foothold_source.hpp"
#include "foothold/control/gait_params.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/hexapod_model.hpp"
#include "foothold/robot/leg_kinematics.hpp"

namespace foothold {

/// Terrain height at a point (x, y) [m]; NaN when unknown.
using TerrainHeightFunction = std::function<double(const Eigen::Vector2d&)>;

/// A trunk pose with the joint angles that put the feet on the ground.
struct StandingPose {
  Eigen::Isometry3d trunk_pose = Eigen::Isometry3d::Identity();  ///< trunk → world
  std::array<LegAngles, kLegCount> joints{};                     ///< [rad]
  std::array<Eigen::Vector3d, kLegCount> footholds{};  ///< contact points on the terrain [m]
  /// The trunk clearance the pose was built for [m].
  double trunk_height = 0.0;
  /// The source's answers for the six legs (chooseStandingPose only).
  std::array<ProvidedFoothold, kLegCount> choices{};
  /// Per leg: the source found an acceptable foothold (chooseStandingPose;
  /// false: the leg stands on its nominal foothold).
  std::array<bool, kLegCount> acceptable{};
};

/// No standing pose exists in the start area; the message says why.
class StartPoseError : public InputError {
 public:
  using InputError::InputError;
};

/// Where chooseStandingPose may put the trunk.
struct StartAreaParams {
  /// Largest horizontal distance of the trunk centre from the requested
  /// start [m], ≥ 0.
  double radius = 0.06;
  /// Spacing of the places tried within it [m], > 0.
  double step = 0.02;
  /// Lift of the whole robot above the ground at placement [m], ≥ 0.
  double drop = 0.0005;
  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// Standing pose at (xy, yaw) with trunk clearance `trunk_height` [m],
/// raised by `drop` [m]. Throws InputError naming the leg when a foot's
/// terrain height is unknown or a foot cannot reach the ground there.
[[nodiscard]] StandingPose standingPose(const HexapodModel& model,
                                        const TerrainHeightFunction& height,
                                        const Eigen::Vector2d& xy, double yaw, double trunk_height,
                                        double drop = 0.001);

/// Standing pose near (xy, yaw) on footholds chosen by `source` (see the
/// header comment), with the gait's trunk clearance, terrain clearance and
/// height search step. Throws StartPoseError when no place of the start area
/// and no clearance in the robot's range gives a pose, naming the reason
/// found at the requested place; InputError for non-finite arguments.
[[nodiscard]] StandingPose chooseStandingPose(const HexapodModel& model, const GaitParams& gait,
                                              FootholdSource& source, const Eigen::Vector2d& xy,
                                              double yaw, const StartAreaParams& area = {});

}  // namespace foothold
