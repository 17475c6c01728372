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
