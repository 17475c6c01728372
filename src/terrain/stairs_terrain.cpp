#include "foothold/terrain/stairs_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

constexpr double kRiserTolerance = 1e-9;  // [m]

}  // namespace

void StairsParams::validate() const {
  if (!std::isfinite(rise) || rise <= 0.0 || rise > 0.5) {
    throw InputError("stairs: rise must be in (0, 0.5] m, got " + formatNumber(rise));
  }
  if (!std::isfinite(tread) || tread <= 0.0) {
    throw InputError("stairs: tread must be a positive number of metres, got " +
                     formatNumber(tread));
  }
  if (steps < 1 || steps > 1000) {
    throw InputError("stairs: steps must be in [1, 1000], got " + std::to_string(steps));
  }
  if (!std::isfinite(yaw)) throw InputError("stairs: yaw must be finite");
  if (centre.has_value() && !centre->allFinite()) {
    throw InputError("stairs: centre must be finite");
  }
}

HeightGrid generateStairsTerrain(const GridGeometry& geometry, const StairsParams& params) {
  params.validate();
  HeightGrid grid(geometry, 0.0);
  const Eigen::Vector2d centre = params.centre.value_or(gridCentre(geometry));
  const double c = std::cos(params.yaw);
  const double s = std::sin(params.yaw);
  const double first_riser = -0.5 * params.steps * params.tread;
  for (int i = 0; i < grid.rows(); ++i) {
    const double dy = geometry.origin.y() + i * geometry.resolution - centre.y();
    for (int j = 0; j < grid.cols(); ++j) {
      const double dx = geometry.origin.x() + j * geometry.resolution - centre.x();
      const double u = c * dx + s * dy;
      const double step = std::floor((u - first_riser + kRiserTolerance) / params.tread) + 1.0;
      grid(i, j) = params.rise * std::clamp(step, 0.0, static_cast<double>(params.steps));
    }
  }
  return grid;
}

}  // namespace foothold
