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
// of the footholds' heights along the heading, computed here. On an incline
// that pitch is the ground's own, which a level trunk walks with less slip;
// `pitch_steps_only` therefore follows only the part of it that the ground
// under each foot does not explain (a flight of steps has level treads), and
// `pitch_dead_band_deg` ignores the few degrees of pitch that rough ground
// gives any six footholds.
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

/// Half the span over which groundPitch() is taken at a foothold [m]: two
/// cells of a 5 mm map either side of the foot.
inline constexpr double kGroundPitchHalfSpan = 0.01;

/// The pitch [rad, footholdPitch's convention] of the ground at a foothold
/// from the terrain heights `behind` and `ahead` of it, kGroundPitchHalfSpan
/// back and forward along the heading [m]: −atan((ahead − behind) / (2 ·
/// kGroundPitchHalfSpan)); NaN when either height is unknown (NaN).
[[nodiscard]] double groundPitch(double behind, double ahead) noexcept;

/// The footholds' pitch less the median of the legs' ground pitches
/// (groundPitch(), NaN entries left out; 0 subtracted when all are NaN):
/// the part of the footholds' pitch that the slope of the ground under the
/// feet does not explain — a flight of steps' pitch, not an incline's. The
/// median, so that a foot whose span reaches over a riser does not cancel
/// the flight's pitch.
[[nodiscard]] double stepPitch(const std::array<Eigen::Vector3d, kLegCount>& footholds,
                               const std::array<double, kLegCount>& ground_pitches,
                               double yaw) noexcept;

/// A soft dead band: `pitch` less its clamp to [−band, band], so 0 within the
/// band and continuous at its edges [rad]. `band` ≥ 0.
[[nodiscard]] double softDeadBand(double pitch, double band) noexcept;

}  // namespace foothold
