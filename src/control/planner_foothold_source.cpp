#include "foothold/control/planner_foothold_source.hpp"

#include "foothold/core/error.hpp"

namespace foothold {

PlannerFootholdSource::PlannerFootholdSource(const HexapodModel& model, FootholdPlanner& planner,
                                             const HeightGrid& map, const CertaintyGrid* certainty,
                                             const Grid<std::uint8_t>* inferred,
                                             const HeightGrid* coefficient_map)
    : model_(&model),
      planner_(&planner),
      map_(&map),
      certainty_(certainty),
      inferred_(inferred),
      coefficient_map_(coefficient_map) {
  if (certainty != nullptr && !certainty->geometry().sameAs(map.geometry())) {
    throw InputError("foothold source: the certainty layer's geometry differs from the map's");
  }
  if (inferred != nullptr && !inferred->geometry().sameAs(map.geometry())) {
    throw InputError("foothold source: the inferred layer's geometry differs from the map's");
  }
  if (coefficient_map != nullptr && !coefficient_map->geometry().sameAs(map.geometry())) {
    throw InputError("foothold source: the coefficient heights' geometry differs from the map's");
  }
  workspace_.resize(planner.windowSize());
}

ProvidedFoothold PlannerFootholdSource::choose(const FootholdRequest& request) {
  const HexapodModel& model = *model_;
  const HeightGrid& map = *map_;
  const ReachabilityPredicate reachable = [&model, &request,
                                           &map](const Eigen::Vector3d& foothold) {
    return isFootholdReachableForRequest(model, request, foothold) &&
           hasFootSupport(map, foothold, request.support_radius, request.wall_radius,
                          request.support_drop);
  };
  const FootholdQuery query{.map = *map_,
                            .nominal_xy = request.nominal_xy,
                            .foot_direction = request.touchdown_direction,
                            .certainty = certainty_,
                            .inferred = inferred_,
                            .reachable = &reachable,
                            .coefficient_map = coefficient_map_};
  const FootholdChoice choice = planner_->choose(query, workspace_);
  ProvidedFoothold answer;
  if (!choice.found) return answer;
  const auto i = static_cast<std::size_t>(choice.window_index);
  const FeatureWindow& w = workspace_.features;
  answer.found = true;
  answer.position = choice.position;
  answer.coefficients = TerrainCoefficients{w.k1[i], w.k2[i], w.k3[i], w.k4[i]};
  answer.q = choice.q;
  return answer;
}

double PlannerFootholdSource::terrainHeight(const Eigen::Vector2d& xy) const {
  return interpolateHeight(*map_, xy);
}

}  // namespace foothold
