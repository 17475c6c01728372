#include "foothold/terrain/rocky_terrain.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "cell_shapes.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "portable_random.hpp"

namespace foothold {
namespace {

using portable_random::uniform;

constexpr int kPlacementAttempts = 1000;
constexpr int kMaxRocksPerClass = 10000;
constexpr double kFitTolerance = 1e-9;  // [m]

std::string_view placementName(RockPlacement placement) {
  switch (placement) {
    case RockPlacement::kAnywhere:
      return "anywhere";
    case RockPlacement::kInsideCorridor:
      return "inside the corridor";
    case RockPlacement::kOutsideCorridor:
      return "outside the corridor";
    case RockPlacement::kBesideCorridor:
      return "beside the corridor";
  }
  return "?";
}

void requirePositive(double value, const std::string& what) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError("rocky terrain: " + what + " must be a positive number of metres, got " +
                     formatNumber(value));
  }
}

// The axis-aligned box of cell centres [m].
struct Box {
  Eigen::Vector2d low;
  Eigen::Vector2d high;
  [[nodiscard]] bool containsDisc(const Eigen::Vector2d& c, double radius) const {
    return c.x() - radius >= low.x() - kFitTolerance && c.y() - radius >= low.y() - kFitTolerance &&
           c.x() + radius <= high.x() + kFitTolerance && c.y() + radius <= high.y() + kFitTolerance;
  }
};

Box cellCentreBox(const GridGeometry& g) {
  return {g.origin,
          g.origin + Eigen::Vector2d((g.cols - 1) * g.resolution, (g.rows - 1) * g.resolution)};
}

bool placementAllows(const RockyTerrainParams& params, RockPlacement placement, double distance,
                     double radius) {
  const double edge = params.corridor_half_width;
  switch (placement) {
    case RockPlacement::kAnywhere:
      return true;
    case RockPlacement::kInsideCorridor:
      return distance <= edge;
    case RockPlacement::kOutsideCorridor:
      return distance >= edge + radius;
    case RockPlacement::kBesideCorridor:
      return distance >= edge + radius && distance <= edge + radius + params.beside_band;
  }
  return false;
}

// z ← max(z, rock) over the rock's footprint.
void drawRock(HeightGrid& grid, const Rock& rock) {
  cell_shapes::forEachCellInEllipse(grid.geometry(), rock.centre, rock.semi_major, rock.semi_minor,
                                    rock.yaw, [&](int i, int j, double rho2) {
                                      grid(i, j) =
                                          std::max(grid(i, j), rock.height * std::sqrt(1.0 - rho2));
                                    });
}

}  // namespace

std::vector<Eigen::Vector2d> paperRockyPath() {
  const double turn = std::numbers::pi / 4.0;
  return {{0.0, 0.0},
          {0.5, 0.0},
          {0.5, 0.06},
          {0.5 + 0.1 * std::cos(turn), 0.06 + 0.1 * std::sin(turn)}};
}

std::vector<RockClass> defaultRockClasses() {
  return {
      {.count = 6,
       .height_min = 0.10,
       .height_max = 0.15,
       .radius_min = 0.08,
       .radius_max = 0.14,
       .placement = RockPlacement::kBesideCorridor},
      {.count = 20,
       .height_min = 0.04,
       .height_max = 0.11,
       .radius_min = 0.03,
       .radius_max = 0.08,
       .placement = RockPlacement::kOutsideCorridor},
      {.count = 8,
       .height_min = 0.03,
       .height_max = 0.065,
       .radius_min = 0.03,
       .radius_max = 0.06,
       .placement = RockPlacement::kInsideCorridor},
      {.count = 150,
       .height_min = 0.005,
       .height_max = 0.025,
       .radius_min = 0.01,
       .radius_max = 0.03,
       .placement = RockPlacement::kAnywhere},
  };
}

double distanceToPath(std::span<const Eigen::Vector2d> path, const Eigen::Vector2d& xy) noexcept {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double best = (xy - path.front()).norm();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector2d a = path[k - 1];
    const Eigen::Vector2d ab = path[k] - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((xy - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (xy - (a + t * ab)).norm());
  }
  return best;
}

void RockyTerrainParams::validate() const {
  if (start.has_value() && !start->allFinite()) {
    throw InputError("rocky terrain: start must be finite");
  }
  if (!std::isfinite(start_heading))
    throw InputError("rocky terrain: start heading must be finite");
  if (path.size() < 2) {
    throw InputError("rocky terrain: the path needs at least two waypoints, got " +
                     std::to_string(path.size()));
  }
  for (const Eigen::Vector2d& p : path) {
    if (!p.allFinite()) throw InputError("rocky terrain: path waypoints must be finite");
  }
  requirePositive(corridor_half_width, "corridor half-width");
  requirePositive(corridor_max_height, "corridor max height");
  requirePositive(start_clear_radius, "start clear radius");
  if (!std::isfinite(beside_band) || beside_band < 0.0) {
    throw InputError("rocky terrain: beside band must be >= 0 m, got " + formatNumber(beside_band));
  }
  if (!std::isfinite(min_aspect) || min_aspect <= 0.0 || min_aspect > 1.0) {
    throw InputError("rocky terrain: min aspect must be in (0, 1], got " +
                     formatNumber(min_aspect));
  }
  ground.validate();
  if (ground.amplitude > corridor_max_height) {
    throw InputError("rocky terrain: ground amplitude " + formatNumber(ground.amplitude) +
                     " m exceeds the corridor max height " + formatNumber(corridor_max_height) +
                     " m");
  }
  for (std::size_t k = 0; k < rock_classes.size(); ++k) {
    const RockClass& rc = rock_classes[k];
    const std::string name = "rock class " + std::to_string(k);
    if (rc.count < 0 || rc.count > kMaxRocksPerClass) {
      throw InputError("rocky terrain: " + name + ": count must be in [0, " +
                       std::to_string(kMaxRocksPerClass) + "], got " + std::to_string(rc.count));
    }
    requirePositive(rc.height_min, name + " height min");
    requirePositive(rc.radius_min, name + " radius min");
    if (!std::isfinite(rc.height_max) || rc.height_max < rc.height_min || rc.height_max > 1.0) {
      throw InputError("rocky terrain: " + name +
                       ": height max must be in [height min, 1] m, got " +
                       formatNumber(rc.height_max));
    }
    if (!std::isfinite(rc.radius_max) || rc.radius_max < rc.radius_min) {
      throw InputError("rocky terrain: " + name + ": radius max must be >= radius min, got " +
                       formatNumber(rc.radius_max));
    }
    const bool may_enter_corridor =
        rc.placement == RockPlacement::kAnywhere || rc.placement == RockPlacement::kInsideCorridor;
    if (may_enter_corridor && rc.height_max > corridor_max_height) {
      throw InputError("rocky terrain: " + name + " (placed " +
                       std::string(placementName(rc.placement)) + ") has height max " +
                       formatNumber(rc.height_max) + " m above the corridor max height " +
                       formatNumber(corridor_max_height) + " m");
    }
  }
}

RockyTerrain generateRockyTerrain(const GridGeometry& geometry, const RockyTerrainParams& params,
                                  std::uint64_t seed) {
  params.validate();
  geometry.validate();
  const Box box = cellCentreBox(geometry);

  RockyTerrain scene;
  scene.start = params.start.value_or(
      Eigen::Vector2d(box.low.x() + 0.25, 0.5 * (box.low.y() + box.high.y())));
  scene.start_heading = params.start_heading;
  scene.corridor_half_width = params.corridor_half_width;
  const Eigen::Rotation2Dd heading(params.start_heading);
  for (const Eigen::Vector2d& p : params.path) {
    scene.path.push_back(scene.start + heading * (p - params.path.front()));
  }

  if (!box.containsDisc(scene.start, params.start_clear_radius)) {
    throw InputError("rocky terrain: the start area (radius " +
                     formatNumber(params.start_clear_radius) + " m around (" +
                     formatNumber(scene.start.x()) + ", " + formatNumber(scene.start.y()) +
                     ")) does not fit in the grid");
  }
  for (const Eigen::Vector2d& p : scene.path) {
    if (!box.containsDisc(p, params.corridor_half_width)) {
      throw InputError("rocky terrain: the corridor (half-width " +
                       formatNumber(params.corridor_half_width) + " m) around waypoint (" +
                       formatNumber(p.x()) + ", " + formatNumber(p.y()) +
                       ") does not fit in the grid");
    }
  }

  std::mt19937_64 rng(seed);
  scene.heights = generateRoughTerrain(geometry, params.ground, rng());

  for (std::size_t k = 0; k < params.rock_classes.size(); ++k) {
    const RockClass& rc = params.rock_classes[k];
    for (int n = 0; n < rc.count; ++n) {
      Rock rock;
      rock.rock_class = static_cast<int>(k);
      // The first rock of a class has the class's top height, so the extremes
      // the scenario is about (the >13 cm boulder, the 6.5 cm step) always exist.
      rock.height = n == 0 ? rc.height_max : uniform(rng, rc.height_min, rc.height_max);
      rock.semi_major = uniform(rng, rc.radius_min, rc.radius_max);
      rock.semi_minor = rock.semi_major * uniform(rng, params.min_aspect, 1.0);
      rock.yaw = uniform(rng, 0.0, std::numbers::pi);
      const double a = rock.semi_major;
      bool placed = false;
      for (int attempt = 0; attempt < kPlacementAttempts && !placed; ++attempt) {
        // Centres sit on cell centres so the grid holds every rock's peak.
        const Eigen::Vector2d raw(uniform(rng, box.low.x() + a, box.high.x() - a),
                                  uniform(rng, box.low.y() + a, box.high.y() - a));
        const Eigen::Vector2d c =
            geometry.origin +
            ((raw - geometry.origin) / geometry.resolution).array().round().matrix() *
                geometry.resolution;
        if (!box.containsDisc(c, a)) continue;
        if ((c - scene.start).norm() < params.start_clear_radius + a) continue;
        if (!placementAllows(params, rc.placement, distanceToPath(scene.path, c), a)) continue;
        rock.centre = c;
        placed = true;
      }
      if (!placed) {
        throw InputError("rocky terrain: could not place rock " + std::to_string(n) +
                         " of rock class " + std::to_string(k) + " (radius " + formatNumber(a) +
                         " m, " + std::string(placementName(rc.placement)) + ") in " +
                         std::to_string(kPlacementAttempts) +
                         " tries: the grid is too small for the path, corridor and start area");
      }
      drawRock(scene.heights, rock);
      scene.rocks.push_back(rock);
    }
  }
  return scene;
}

}  // namespace foothold
