// The body height rule over uneven ground, shared by the start posture and
// the walking gait.
//
// The trunk stands at the mean height of its footholds plus the commanded
// clearance (Belter et al. 2010, §IV-B); over stones, blocks or rubble that
// may put the trunk's underside on the terrain under it. So the rule also
// keeps the underside a margin above the highest known terrain under the
// trunk's footprint (grown on every side, since the trunk drifts from its
// commanded path when feet slip), but never higher than the legs allow over
// the footholds.
#pragma once

#include <Eigen/Core>

#include "foothold/control/foothold_source.hpp"
#include "foothold/robot/hexapod_model.hpp"

namespace foothold {

/// Margin around the trunk's footprint within which terrain counts as being
/// under the trunk [m].
inline constexpr double kTrunkFootprintMargin = 0.02;

/// Highest known terrain under the trunk's footprint at (xy, yaw), grown by
/// `margin` on every side, sampled every 1 cm [m]; −infinity when nothing
/// there is known.
[[nodiscard]] double highestTerrainUnderTrunk(const HexapodModel& model,
                                              const FootholdSource& terrain,
                                              const Eigen::Vector2d& xy, double yaw,
                                              double margin = kTrunkFootprintMargin);

/// Height of the trunk origin [m] by the body height rule: `support` (mean
/// foothold height) plus the origin height at clearance `trunk_height`, raised
/// until the underside is `terrain_clearance` above `terrain_under_trunk`
/// (skipped when `terrain_clearance` ≤ 0 or the terrain is unknown), but not
/// above the origin height at the model's largest clearance.
[[nodiscard]] double trunkOriginOverFootholds(const HexapodModel& model, double support,
                                              double trunk_height, double terrain_under_trunk,
                                              double terrain_clearance) noexcept;

}  // namespace foothold
