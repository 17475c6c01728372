#include "foothold/terrain/rubble_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cell_shapes.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "portable_random.hpp"

namespace foothold {
namespace {

using portable_random::uniform;

constexpr int kMaxRocks = 1000000;

void requireFraction(double value, double low_open, double high, const char* what) {
  if (!std::isfinite(value) || value <= low_open || value > high) {
    throw InputError(std::string("rubble: ") + what + " must be in (" + formatNumber(low_open) +
                     ", " + formatNumber(high) + "], got " + formatNumber(value));
  }
}

}  // namespace

void RubbleParams::validate() const {
  requireFraction(diameter_min, 0.0, 1.0, "diameter min [m]");
  requireFraction(diameter_max, 0.0, 1.0, "diameter max [m]");
  if (diameter_max < diameter_min) {
    throw InputError("rubble: diameter max " + formatNumber(diameter_max) +
                     " m is below diameter min " + formatNumber(diameter_min) + " m");
  }
  requireFraction(height_ratio_min, 0.0, 1.0, "height ratio min");
  requireFraction(height_ratio_max, 0.0, 1.0, "height ratio max");
  if (height_ratio_max < height_ratio_min) {
    throw InputError("rubble: height ratio max " + formatNumber(height_ratio_max) +
                     " is below height ratio min " + formatNumber(height_ratio_min));
  }
  requireFraction(min_aspect, 0.0, 1.0, "min aspect");
  requireFraction(coverage, 0.0, 0.95, "coverage");
  ground.validate();
}

HeightGrid generateRubbleTerrain(const GridGeometry& geometry, const RubbleParams& params,
                                 std::uint64_t seed) {
  params.validate();
  geometry.validate();
  std::mt19937_64 rng(seed);
  HeightGrid grid = generateRoughTerrain(geometry, params.ground, rng());

  const cell_shapes::ScatterArea area =
      cell_shapes::scatterArea(geometry, 0.5 * params.diameter_max, params.coverage);
  const Eigen::Vector2d& low = area.low;
  const Eigen::Vector2d& high = area.high;
  const std::size_t target = area.target_cells;

  std::vector<unsigned char> covered(geometry.cellCount(), 0);
  std::size_t covered_count = 0;
  for (int n = 0; covered_count < target; ++n) {
    if (n == kMaxRocks) {
      throw InputError("rubble: coverage " + formatNumber(params.coverage) + " not reached with " +
                       std::to_string(kMaxRocks) + " rocks");
    }
    const double diameter = uniform(rng, params.diameter_min, params.diameter_max);
    const double a = 0.5 * diameter;
    const double b = a * uniform(rng, params.min_aspect, 1.0);
    const double yaw = uniform(rng, 0.0, std::numbers::pi);
    const double height = diameter * uniform(rng, params.height_ratio_min, params.height_ratio_max);
    const Eigen::Vector2d centre(uniform(rng, low.x(), high.x()), uniform(rng, low.y(), high.y()));
    cell_shapes::forEachCellInEllipse(geometry, centre, a, b, yaw, [&](int i, int j, double rho2) {
      const std::size_t k = static_cast<std::size_t>(i) * geometry.cols + j;
      grid.values()[k] = std::max(grid.values()[k], height * std::sqrt(1.0 - rho2));
      covered_count += covered[k] == 0 ? 1 : 0;
      covered[k] = 1;
    });
  }
  return grid;
}

}  // namespace foothold
