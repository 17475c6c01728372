#include "foothold/control/foothold_provider.hpp"

#include <cmath>

#include "foothold/robot/leg_kinematics.hpp"

namespace foothold {

bool isFootholdReachableForRequest(const HexapodModel& model, const FootholdRequest& request,
                                   const Eigen::Vector3d& foothold) {
  return !(foothold.z() < request.lowest_height) &&
         isFootholdReachable(model, request.leg, request.trunk_at_touchdown, foothold) &&
         isFootholdReachable(model, request.leg, request.trunk_at_lift_off, foothold);
}

bool hasFootSupport(const HeightGrid& map, const Eigen::Vector3d& foothold, double radius,
                    double drop) noexcept {
  if (!(radius > 0.0)) return true;
  const GridGeometry& g = map.geometry();
  const auto centre = cellContaining(g, foothold.head<2>());
  if (!centre) return true;
  const int reach = static_cast<int>(std::floor(radius / g.resolution + 1e-9));
  const double r2 = radius * radius + 1e-12;
  const double lowest = foothold.z() - drop;
  const double highest = foothold.z() + drop;
  for (int di = -reach; di <= reach; ++di) {
    const int i = centre->row + di;
    if (i < 0 || i >= g.rows) continue;
    for (int dj = -reach; dj <= reach; ++dj) {
      const int j = centre->col + dj;
      if (j < 0 || j >= g.cols) continue;
      const double dx = dj * g.resolution, dy = di * g.resolution;
      if (dx * dx + dy * dy > r2) continue;
      const double z = map(i, j);
      if (z < lowest || z > highest) return false;  // NaN (unknown) compares false
    }
  }
  return true;
}

GridNominalProvider::GridNominalProvider(const HexapodModel& model, const HeightGrid& map)
    : model_(&model), map_(&map) {}

ProvidedFoothold GridNominalProvider::choose(const FootholdRequest& request) {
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

double GridNominalProvider::terrainHeight(const Eigen::Vector2d& xy) const {
  return interpolateHeight(*map_, xy);
}

}  // namespace foothold
