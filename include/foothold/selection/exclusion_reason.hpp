// Why a cell of the search window cannot be a foothold.
//
// Every planner (foothold_planner.hpp) labels each cell of its window with
// the first test the cell fails, in the planner's documented order, or
// kNone when it is acceptable. The labels are for inspection (Fig. 6, the
// `score` command's CSV); the choice is the best kNone cell.
#pragma once

#include <cstdint>
#include <string_view>

namespace foothold {

/// The first reason a planner rejected a cell.
enum class ExclusionReason : std::uint8_t {
  kNone = 0,               ///< acceptable
  kUnknown,                ///< off the map, unknown height, or a needed coefficient is NaN
  kLowCertainty,           ///< map certainty below the minimum
  kInferred,               ///< height was inferred by the map filter, not measured
  kOutsideTrainingBounds,  ///< coefficients outside the decision surface's training bounds
  kQAboveMax,              ///< Q above the threshold
  kUnreachable,            ///< the leg cannot reach the cell
  kHole,                   ///< heuristic: the cell lies in a hole
  kSteepSlope,             ///< heuristic: slope above the limit
  kNearTopEdge,            ///< heuristic: close to the top edge of a drop
  kNearCliffBase,          ///< heuristic: close to the base of a rise
  kNotNominal,             ///< nominal planner: not the nominal cell (not assessed)
};

/// Lower-case snake name, e.g. "outside_training_bounds"; "none" for kNone.
[[nodiscard]] std::string_view exclusionName(ExclusionReason reason) noexcept;

}  // namespace foothold
