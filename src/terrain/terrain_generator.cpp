#include "foothold/terrain/terrain_generator.hpp"

#include <cmath>
#include <string>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/terrain/ground_primitive.hpp"
#include "foothold/terrain/rocky_terrain.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/stairs_terrain.hpp"

namespace foothold {
namespace {

// Number of cell centres spanning `length` at `resolution`, checked in double
// so an absurd request cannot overflow an int.
double samplesAlong(double length, double resolution, const char* axis) {
  if (!std::isfinite(length) || length < resolution) {
    throw InputError(std::string("terrain ") + axis + " size must be at least the resolution (" +
                     formatNumber(resolution) + " m), got " + formatNumber(length) + " m");
  }
  return std::round(length / resolution) + 1.0;
}

void refuse(TerrainKind kind, bool given, const char* knob) {
  if (given) {
    throw InputError(std::string(knob) + " does not apply to terrain kind '" +
                     std::string(toString(kind)) + "'");
  }
}

}  // namespace

GridGeometry terrainGeometry(const Eigen::Vector2d& size, double resolution,
                             const Eigen::Vector2d& origin) {
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    throw InputError("terrain resolution must be a positive number of metres, got " +
                     formatNumber(resolution));
  }
  if (!origin.allFinite()) throw InputError("terrain origin must be finite");
  const double cols = samplesAlong(size.x(), resolution, "x");
  const double rows = samplesAlong(size.y(), resolution, "y");
  if (rows * cols > static_cast<double>(kMaxGridCells)) {
    throw InputError("terrain of " + formatNumber(size.x()) + " x " + formatNumber(size.y()) +
                     " m at " + formatNumber(resolution) + " m needs " + formatNumber(rows) +
                     " x " + formatNumber(cols) + " cells, more than the limit of " +
                     std::to_string(kMaxGridCells));
  }
  GridGeometry geometry;
  geometry.rows = static_cast<int>(rows);
  geometry.cols = static_cast<int>(cols);
  geometry.resolution = resolution;
  geometry.origin = origin;
  geometry.validate();
  return geometry;
}

Eigen::Vector2d gridCentre(const GridGeometry& geometry) noexcept {
  return geometry.origin +
         0.5 * geometry.resolution * Eigen::Vector2d(geometry.cols - 1, geometry.rows - 1);
}

Eigen::Vector2d defaultTerrainSize(TerrainKind kind) noexcept {
  switch (kind) {
    case TerrainKind::kFlat:
    case TerrainKind::kRough:
      return {2.0, 2.0};
    case TerrainKind::kRocky:
      return {1.5, 1.5};
    case TerrainKind::kStairs:
      return {2.0, 1.0};
    default:
      return {0.5, 0.5};
  }
}

HeightGrid generateTerrain(const TerrainRequest& request) {
  const TerrainKind kind = request.kind;
  const GridGeometry geometry = terrainGeometry(request.size.value_or(defaultTerrainSize(kind)),
                                                request.resolution, request.origin);

  if (const auto primitive = toPrimitiveKind(kind)) {
    PrimitiveSpec spec;
    spec.kind = *primitive;
    spec.height = request.height.value_or(spec.height);
    spec.yaw = request.yaw.value_or(0.0);
    spec.centre = request.centre.value_or(gridCentre(geometry));
    spec.size = request.feature_size;
    return generatePrimitiveTerrain(geometry, spec);
  }
  switch (kind) {
    case TerrainKind::kRough: {
      refuse(kind, request.yaw.has_value(), "yaw");
      refuse(kind, request.centre.has_value(), "centre");
      RoughTerrainParams params;
      params.amplitude = request.height.value_or(params.amplitude);
      params.feature_length = request.feature_size.value_or(params.feature_length);
      return generateRoughTerrain(geometry, params, request.seed);
    }
    case TerrainKind::kRocky: {
      refuse(kind, request.height.has_value(), "height");
      refuse(kind, request.yaw.has_value(), "yaw");
      refuse(kind, request.centre.has_value(), "centre");
      refuse(kind, request.feature_size.has_value(), "feature size");
      return generateRockyTerrain(geometry, RockyTerrainParams{}, request.seed).heights;
    }
    case TerrainKind::kStairs: {
      StairsParams params;
      params.rise = request.height.value_or(params.rise);
      params.tread = request.feature_size.value_or(params.tread);
      params.yaw = request.yaw.value_or(params.yaw);
      params.centre = request.centre;
      return generateStairsTerrain(geometry, params);
    }
    default:
      break;
  }
  throw InputError("terrain kind '" + std::string(toString(kind)) + "' has no generator");
}

}  // namespace foothold
