// Where to put a robot so that it stands on uneven ground: the start
// posture of a walk.
//
// The trunk is level at the requested (x, y, yaw) and clearance; each foot
// stands on the terrain at its nominal stance (x, y); the trunk height is
// the clearance above the mean of the six foot contact heights (the body
// height rule of the gait, DESIGN.md §4). The joint angles come from the
// inverse kinematics. `drop` lifts the whole robot so that it starts just
// above the ground and settles onto it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>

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
};

/// Standing pose at (xy, yaw) with trunk clearance `trunk_height` [m],
/// raised by `drop` [m]. Throws InputError naming the leg when a foot's
/// terrain height is unknown or a foot cannot reach the ground there.
[[nodiscard]] StandingPose standingPose(const HexapodModel& model,
                                        const TerrainHeightFunction& height,
                                        const Eigen::Vector2d& xy, double yaw, double trunk_height,
                                        double drop = 0.001);

}  // namespace foothold
