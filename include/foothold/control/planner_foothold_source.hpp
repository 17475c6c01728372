// Adapter from the selection module's planners to the controller's
// FootholdSource boundary.
//
// Any FootholdPlanner — the learned SurfacePlanner (decision surface), or
// the nominal, random and heuristic baselines — plus a height map (the true
// terrain, or a snapshot of the ElevationMap the sensor builds, with its
// certainty and inferred layers) becomes a FootholdSource. The planner's
// reachability test is the leg's inverse kinematics at both trunk poses of
// the request (isFootholdReachableForRequest). The adapter owns the
// planner's SelectionWorkspace, so after the first search nothing allocates.
#pragma once

#include <cstdint>
#include <string_view>

#include "foothold/control/foothold_source.hpp"
#include "foothold/selection/foothold_planner.hpp"

namespace foothold {

/// A FootholdPlanner over a map, as a FootholdSource. Holds references:
/// the model, the planner and the grids must outlive it; the grids may change
/// between calls (a map being built) but not their geometry.
class PlannerFootholdSource final : public FootholdSource {
 public:
  /// `certainty` and `inferred` are optional layers on the map's geometry,
  /// and so is `coefficient_map`, the heights the planner computes the
  /// terrain coefficients from (FootholdQuery::coefficient_map; InputError
  /// when a geometry differs). The foot support test and terrainHeight()
  /// read `map`.
  PlannerFootholdSource(const HexapodModel& model, FootholdPlanner& planner, const HeightGrid& map,
                        const CertaintyGrid* certainty = nullptr,
                        const Grid<std::uint8_t>* inferred = nullptr,
                        const HeightGrid* coefficient_map = nullptr);

  [[nodiscard]] std::string_view name() const noexcept override { return planner_->name(); }
  ProvidedFoothold choose(const FootholdRequest& request) override;
  /// Bilinear height of the map between cell centres; NaN where unknown.
  [[nodiscard]] double terrainHeight(const Eigen::Vector2d& xy) const override;

  /// The per-cell assessment of the last search (Fig. 6).
  [[nodiscard]] const SelectionWorkspace& lastWorkspace() const noexcept { return workspace_; }

 private:
  const HexapodModel* model_;
  FootholdPlanner* planner_;
  const HeightGrid* map_;
  const CertaintyGrid* certainty_;
  const Grid<std::uint8_t>* inferred_;
  const HeightGrid* coefficient_map_;
  SelectionWorkspace workspace_;
};

}  // namespace foothold
