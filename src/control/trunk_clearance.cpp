#include "foothold/control/trunk_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace foothold {

double highestTerrainUnderTrunk(const HexapodModel& model, const FootholdSource& terrain,
                                const Eigen::Vector2d& xy, double yaw, double margin) {
  const Eigen::Vector3d& size = model.trunk().size;
  const double length = size.x() + 2.0 * margin;
  const double width = size.y() + 2.0 * margin;
  const int nx = static_cast<int>(std::ceil(length / 0.01)) + 1;
  const int ny = static_cast<int>(std::ceil(width / 0.01)) + 1;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  double highest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double u = length * (static_cast<double>(i) / (nx - 1) - 0.5);
      const double v = width * (static_cast<double>(j) / (ny - 1) - 0.5);
      const double z = terrain.terrainHeight(xy + Eigen::Vector2d(c * u - s * v, s * u + c * v));
      if (std::isfinite(z)) highest = std::max(highest, z);
    }
  }
  return highest;
}

double trunkOriginOverFootholds(const HexapodModel& model, double support, double trunk_height,
                                double terrain_under_trunk, double terrain_clearance) noexcept {
  const double z = support + model.trunkOriginHeight(trunk_height);
  if (!(terrain_clearance > 0.0) || !std::isfinite(terrain_under_trunk)) return z;
  const double highest = support + model.trunkOriginHeight(model.stance().max_trunk_height);
  return std::clamp(terrain_under_trunk + terrain_clearance + 0.5 * model.trunk().size.z(), z,
                    std::max(z, highest));
}

}  // namespace foothold
