#include "foothold/selection/exclusion_reason.hpp"

namespace foothold {

std::string_view exclusionName(ExclusionReason reason) noexcept {
  switch (reason) {
    case ExclusionReason::kNone:
      return "none";
    case ExclusionReason::kUnknown:
      return "unknown";
    case ExclusionReason::kLowCertainty:
      return "low_certainty";
    case ExclusionReason::kInferred:
      return "inferred";
    case ExclusionReason::kOutsideTrainingBounds:
      return "outside_training_bounds";
    case ExclusionReason::kQAboveMax:
      return "q_above_max";
    case ExclusionReason::kUnreachable:
      return "unreachable";
    case ExclusionReason::kHole:
      return "hole";
    case ExclusionReason::kSteepSlope:
      return "steep_slope";
    case ExclusionReason::kNearTopEdge:
      return "near_top_edge";
    case ExclusionReason::kNearCliffBase:
      return "near_cliff_base";
    case ExclusionReason::kNotNominal:
      return "not_nominal";
  }
  return "unknown_reason";
}

}  // namespace foothold
