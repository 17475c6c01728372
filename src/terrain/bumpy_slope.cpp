#include "foothold/terrain/bumpy_slope.hpp"

#include <cmath>
#include <string>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kMaxInclination = 1.2;  // [rad]: tan stays below 2.6

}  // namespace

void BumpySlopeParams::validate() const {
  if (!std::isfinite(inclination) || inclination < 0.0 || inclination > kMaxInclination) {
    throw InputError("bumpy slope: inclination must be in [0, " + formatNumber(kMaxInclination) +
                     "] rad, got " + formatNumber(inclination));
  }
  if (!std::isfinite(downhill_direction)) {
    throw InputError("bumpy slope: downhill direction must be finite");
  }
  if (!anchor.allFinite()) throw InputError("bumpy slope: anchor must be finite");
  if (bumps.has_value()) bumps->validate();
}

HeightGrid generateBumpySlope(const GridGeometry& geometry, const BumpySlopeParams& params,
                              std::uint64_t seed) {
  params.validate();
  geometry.validate();
  HeightGrid grid = params.bumps.has_value() ? generateRoughTerrain(geometry, *params.bumps, seed)
                                             : HeightGrid(geometry, 0.0);
  const double centre_offset = params.bumps.has_value() ? 0.5 * params.bumps->amplitude : 0.0;
  const double gradient = std::tan(params.inclination);
  const double c = std::cos(params.downhill_direction);
  const double s = std::sin(params.downhill_direction);
  for (int i = 0; i < grid.rows(); ++i) {
    const double dy = geometry.origin.y() + i * geometry.resolution - params.anchor.y();
    for (int j = 0; j < grid.cols(); ++j) {
      const double dx = geometry.origin.x() + j * geometry.resolution - params.anchor.x();
      grid(i, j) += -gradient * (c * dx + s * dy) - centre_offset;
    }
  }
  return grid;
}

}  // namespace foothold
