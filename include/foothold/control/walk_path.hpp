// The path a walk follows: straight, sideways and turning segments, and the
// per-half-cycle trunk motions (body steps) the gait executes them with.
//
// A path string lists segments separated by ';', executed in order, each a
// verb and a number: "forward D", "back D", "left D", "right D" (metres,
// D ≥ 0) and "turn A" (degrees, positive = left / counter-clockwise seen
// from above, negative = right). Example (the paper's rocky-terrain run):
// "forward 0.5; left 0.06; turn 45; forward 0.1". Spaces are free, verbs
// are lower case, an empty segment (e.g. a trailing ';') is skipped.
//
// planBodySteps cuts each segment into equal body steps no longer than the
// gait's step length (forward/back), lateral step length (left/right) or
// turn step (turn): the trunk motion of one half-cycle, expressed in the
// trunk's frame at the start of that half-cycle.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "foothold/control/gait_params.hpp"

namespace foothold {

/// One segment of a path.
struct PathSegment {
  enum class Kind { kForward, kLateral, kTurn };
  Kind kind = Kind::kForward;
  /// Forward: distance along the heading, negative = back [m]; lateral:
  /// distance to the left, negative = right [m]; turn: angle, positive = left [rad].
  double amount = 0.0;
};

/// Parses a path string (see above). InputError naming the segment on an
/// unknown verb, a missing, extra or non-finite number, a negative distance,
/// or a path without any segment.
[[nodiscard]] std::vector<PathSegment> parseWalkPath(std::string_view text);

/// The trunk motion of one half-cycle, in the trunk frame at its start.
struct BodyStep {
  double dx = 0.0;    ///< forward [m]
  double dy = 0.0;    ///< left [m]
  double dyaw = 0.0;  ///< turn, positive = left [rad]
};

/// Most body steps a path may plan: 10⁵ half-cycles, about a day of walking.
/// More is a typing error (e.g. "turn 1e20"), refused rather than planned.
inline constexpr std::size_t kMaxBodySteps = 100000;

/// Splits the path into equal body steps per segment, each within the
/// gait's step limits; a zero-length segment gives no step. InputError
/// naming the segment when the path would need more than kMaxBodySteps.
[[nodiscard]] std::vector<BodyStep> planBodySteps(const std::vector<PathSegment>& path,
                                                  const GaitParams& gait);

/// Sum of the turns of `path` [rad]: the commanded change of heading.
[[nodiscard]] double totalTurn(const std::vector<PathSegment>& path) noexcept;

}  // namespace foothold
