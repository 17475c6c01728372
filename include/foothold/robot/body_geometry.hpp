// The robot's rigid bodies as shapes and world poses: what a picture of the
// robot needs.
//
// The simulator builds the hexapod from a trunk box, three capsules per leg
// and a foot sphere per leg; BodyShapes holds their sizes (constant for one
// robot) and BodyPoses their world poses at one instant. A walk recording
// stores both, so a viewer can draw the robot without the simulator.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "foothold/robot/leg_id.hpp"

namespace foothold {

/// Sizes of the robot's rigid bodies as the simulator builds them, for
/// drawing them (constant for one simulation).
struct BodyShapes {
  Eigen::Vector3d trunk_size = Eigen::Vector3d::Zero();  ///< box edge lengths x, y, z [m]
  double link_radius = 0.0;                              ///< radius of every leg capsule [m]
  /// Segment length of each capsule (coxa, femur, tibia) of each leg, between
  /// the centres of its end caps [m].
  std::array<std::array<double, 3>, kLegCount> link_length{};
  double foot_radius = 0.0;  ///< [m]
};

/// World poses of every rigid body: the trunk box, the three capsules of each
/// leg (local x along the segment, centre at the segment's middle) and each
/// foot sphere's centre.
struct BodyPoses {
  Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
  std::array<std::array<Eigen::Isometry3d, 3>, kLegCount> links{};
  std::array<Eigen::Vector3d, kLegCount> feet{};
};

}  // namespace foothold
