// The pitch of the ground the feet stand on, for the body control on stairs
// (docs/control.md, "Body control").
//
// By default the levelling holds the trunk level, as the paper's body
// control does. On a flight of stairs the front feet stand a tread or two
// above the rear ones; a level trunk then leaves the front legs folded and
// the rear legs stretched towards the ends of their reach, and the feet
// slip for several steps. The gait option `pitch_follows_footholds` levels
// the trunk to a fraction of the pitch of the footholds instead: the pitch
// at which the trunk's forward axis runs parallel to the least-squares line
// of the footholds' heights along the heading, computed here.
#pragma once

#include <Eigen/Core>
#include <array>

#include "foothold/robot/leg_id.hpp"

namespace foothold {

/// The trunk pitch [rad; robot/trunk_pose.hpp's convention, positive lowers
/// the nose] parallel to the footholds: −atan(s), with s the least-squares
/// slope of the footholds' z against their distance along the heading `yaw`
/// [rad]. 0 when the footholds do not spread along the heading (less than
/// 1 mm² of spread) or a foothold is not finite.
[[nodiscard]] double footholdPitch(const std::array<Eigen::Vector3d, kLegCount>& footholds,
                                   double yaw) noexcept;

}  // namespace foothold
