#include "foothold/selection/foothold_planner.hpp"

#include <cmath>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {

void CertaintyParams::validate() const {
  if (!std::isfinite(min_certainty)) {
    throw InputError("min_certainty must be finite, got " + std::to_string(min_certainty));
  }
}

void SelectionWorkspace::resize(int cells_per_side) {
  features.resize(cells_per_side);
  const auto n =
      static_cast<std::size_t>(cells_per_side) * static_cast<std::size_t>(cells_per_side);
  q.assign(n, std::nan(""));
  exclusion.assign(n, ExclusionReason::kNone);
  scratch.assign(n, 0);
}

}  // namespace foothold
