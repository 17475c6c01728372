#include "foothold/control/foothold_source.hpp"

#include <algorithm>
#include <cmath>

#include "foothold/robot/leg_kinematics.hpp"

namespace foothold {

bool isFootholdReachableForRequest(const HexapodModel& model, const FootholdRequest& request,
                                   const Eigen::Vector3d& foothold) {
  return !(foothold.z() < request.lowest_height) &&
         isFootholdReachable(model, request.leg, request.trunk_at_touchdown, foothold) &&
         isFootholdReachable(model, request.leg, request.trunk_at_lift_off, foothold);
}

bool hasFootSupport(const HeightGrid& map, const Eigen::Vector3d& foothold, double edge_radius,
                    double wall_radius, double drop) noexcept {
  const double radius = std::max(edge_radius, wall_radius);
  if (!(radius > 0.0)) return true;
  const GridGeometry& g = map.geometry();
  const auto centre = cellContaining(g, foothold.head<2>());
  if (!centre) return true;
  const int reach = static_cast<int>(std::floor(radius / g.resolution + 1e-9));
  const double edge_r2 = edge_radius > 0.0 ? edge_radius * edge_radius + 1e-12 : -1.0;
  const double wall_r2 = wall_radius > 0.0 ? wall_radius * wall_radius + 1e-12 : -1.0;
  const double lowest = foothold.z() - drop;
  const double highest = foothold.z() + drop;
  for (int di = -reach; di <= reach; ++di) {
    const int i = centre->row + di;
    if (i < 0 || i >= g.rows) continue;
    for (int dj = -reach; dj <= reach; ++dj) {
      const int j = centre->col + dj;
      if (j < 0 || j >= g.cols) continue;
      const double dx = dj * g.resolution, dy = di * g.resolution;
      const double d2 = dx * dx + dy * dy;
      const double z = map(i, j);  // NaN (unknown) fails neither test
      if (d2 <= edge_r2 && z < lowest) return false;
      if (d2 <= wall_r2 && z > highest) return false;
    }
  }
  return true;
}

GridNominalSource::GridNominalSource(const HexapodModel& model, const HeightGrid& map)
    : model_(&model), map_(&map) {}

ProvidedFoothold GridNominalSource::choose(const FootholdRequest& request) {
  ProvidedFoothold answer;
  const auto cell = cellContaining(map_->geometry(), request.nominal_xy);
  if (!cell) return answer;
  const double z = (*map_)(*cell);
  if (std::isnan(z)) return answer;
  const Eigen::Vector2d centre = cellCentre(map_->geometry(), *cell);
  const Eigen::Vector3d point(centre.x(), centre.y(), z);
  answer.coefficients =
      computeCoefficients(*map_, *cell, request.touchdown_direction, request.nominal_xy);
  if (!isFootholdReachableForRequest(*model_, request, point)) return answer;
  answer.found = true;
  answer.position = point;
  return answer;
}

double GridNominalSource::terrainHeight(const Eigen::Vector2d& xy) const {
  return interpolateHeight(*map_, xy);
}

}  // namespace foothold
