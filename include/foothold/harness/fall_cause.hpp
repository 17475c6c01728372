// Why a walk fell: the body part, the leg and the time, in a few classes.
//
// The simulation says only that the trunk tilted past the limit or touched
// the terrain. What a user needs to know is what went wrong before that: a
// foot that dropped off its foothold into a gap or hole, a stance leg that
// could not reach its foothold any more, a tip-over, or the trunk meeting
// the terrain while every foot stood where it was sent. classifyFall decides
// from the evidence the walk runner gathers at the moment of the fall, by
// fixed rules in this order:
//  1. a foot in stance or coming down stands more than foot_drop_threshold
//     below the foothold it was sent to → kFootInGap (that leg, the deepest);
//  2. a stance leg's target was out of reach within reach_window before the
//     fall → kLegOutOfReach (that leg, the latest);
//  3. the trunk tilted past the limit → kTipOver;
//  4. the trunk touched the terrain → kTrunkContact (where, in the detail).
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <string>
#include <string_view>

#include "foothold/robot/leg_id.hpp"
#include "foothold/sim/hexapod_simulation.hpp"

namespace foothold {

/// The classes of fall causes.
enum class FallCauseKind : std::uint8_t {
  kNone,           ///< no fall
  kFootInGap,      ///< a foot dropped off its foothold (into a gap or hole)
  kLegOutOfReach,  ///< a stance leg could not reach its foothold
  kTipOver,        ///< roll or pitch past the limit
  kTrunkContact,   ///< the trunk touched the terrain
};

/// Every cause that is a fall, in the order of the rules above.
inline constexpr std::array<FallCauseKind, 4> kFallCauses{
    FallCauseKind::kFootInGap, FallCauseKind::kLegOutOfReach, FallCauseKind::kTipOver,
    FallCauseKind::kTrunkContact};

/// "none", "foot_in_gap", "leg_out_of_reach", "tip_over", "trunk_contact"
/// (the names of summary.json and the benchmark's CSV columns).
[[nodiscard]] std::string_view toString(FallCauseKind kind) noexcept;

/// What the walk runner knows at the moment of a fall.
struct FallEvidence {
  SimulationStatus status = SimulationStatus::kRunning;
  double time = 0.0;               ///< [s]
  double roll = 0.0, pitch = 0.0;  ///< trunk [rad]
  /// Per leg: how far the foot centre stands below the centre planned over its
  /// foothold [m] (positive = lower); NaN for a leg in the air (swinging).
  std::array<double, kLegCount> foot_drop{};
  /// Per leg: the last time its stance target was out of reach [s]; NaN = never.
  std::array<double, kLegCount> last_out_of_reach{};
  /// The lowest point of the trunk's underside relative to the terrain under
  /// it: its position [m] and its clearance [m] (negative = below the surface).
  Eigen::Vector3d lowest_underside_point =
      Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double lowest_underside_clearance = std::numeric_limits<double>::quiet_NaN();

  FallEvidence() {
    foot_drop.fill(std::numeric_limits<double>::quiet_NaN());
    last_out_of_reach.fill(std::numeric_limits<double>::quiet_NaN());
  }
};

/// Thresholds of the rules.
struct FallRules {
  double foot_drop_threshold = 0.015;  ///< [m]: deeper than a foot's slip on a rough cell
  double reach_window = 0.5;           ///< [s]
};

/// The cause of a fall.
struct FallCause {
  FallCauseKind kind = FallCauseKind::kNone;
  std::string body_part;  ///< "foot", "leg", "trunk"; empty for kNone
  int leg = -1;           ///< the leg concerned, −1 for none
  double time = std::numeric_limits<double>::quiet_NaN();  ///< of the fall [s]
  std::string detail;                                      ///< in words, with numbers
};

/// Classifies (see the header comment). A status that is no fall gives kNone.
[[nodiscard]] FallCause classifyFall(const FallEvidence& evidence, const FallRules& rules = {});

}  // namespace foothold
