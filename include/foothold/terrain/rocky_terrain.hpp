// A mock-up of the paper's indoor rocky terrain (§VI, Figs. 8–10).
//
// The paper's map holds obstacles over 13 cm high; the robot walks 0.5 m
// forward, 0.06 m left, turns 45° left and goes 0.1 m ahead, passing by the
// highest rocks and stepping over obstacles of only ~6.5 cm. This generator
// builds such a scene: a trunk path from a start pose near the low-x end, a
// corridor around it (wide enough for the feet) that holds only rocks up to
// corridor_max_height, the tallest boulders just beside the corridor, more
// rocks outside it, pebbles everywhere, and a start area free of rocks.
//
// A rock is a half-ellipsoid z = h·√(1 − (u/a)² − (v/b)²) (semi-axes a ≥ b,
// random yaw), so rocks have steep flanks near their rim like real stones.
// The heights are the maximum of a low rough ground field and all rocks: rocks
// rest on the ground at z = 0 and do not stack. Every random number comes from
// one std::mt19937_64 seeded with `seed`; the same seed, geometry and parameters
// give a bit-identical terrain.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "foothold/grid/grid.hpp"
#include "foothold/terrain/rough_terrain.hpp"

namespace foothold {

/// Where the rocks of one class may lie relative to the corridor. A rock's
/// footprint is the disc of its larger semi-axis a around its centre.
enum class RockPlacement {
  kAnywhere,         ///< centre anywhere (except the start area)
  kInsideCorridor,   ///< centre within the corridor
  kOutsideCorridor,  ///< footprint entirely outside the corridor
  kBesideCorridor,   ///< footprint outside the corridor, at most beside_band from its edge
};

/// One family of rocks: how many, how high, how large, where.
struct RockClass {
  int count = 0;             ///< number of rocks, in [0, 10000]
  double height_min = 0.01;  ///< lowest rock height [m] (> 0)
  double height_max =
      0.02;  ///< highest rock height [m], ≥ height_min, ≤ 1; the class's first rock has it
  double radius_min = 0.01;  ///< smallest larger semi-axis a [m] (> 0)
  double radius_max = 0.02;  ///< largest larger semi-axis a [m], ≥ radius_min
  RockPlacement placement = RockPlacement::kAnywhere;
};

/// The paper's trunk path in the start frame (x forward, y left) [m]: 0.5 m
/// forward, 0.06 m left, turn 45° left, 0.1 m ahead.
[[nodiscard]] std::vector<Eigen::Vector2d> paperRockyPath();

/// The default rock classes: boulders 10–15 cm beside the corridor (a 8–14 cm),
/// rocks 4–11 cm outside it (a 3–8 cm), stepping stones 3–6.5 cm inside it
/// (a 3–6 cm) and pebbles 0.5–2.5 cm anywhere (a 1–3 cm).
[[nodiscard]] std::vector<RockClass> defaultRockClasses();

/// Parameters of the rocky scene. Lengths in metres, angles in radians.
struct RockyTerrainParams {
  /// Trunk start point; unset = 0.25 m in from the grid's low-x edge, at mid-y.
  std::optional<Eigen::Vector2d> start;
  /// Heading of the start pose [rad], counter-clockwise from +x.
  double start_heading = 0.0;
  /// Trunk waypoints in the start frame, the first at (0, 0); at least two.
  std::vector<Eigen::Vector2d> path = paperRockyPath();
  /// Half-width of the corridor around the path [m]: Ragno fits a 33 × 30 cm box,
  /// so its feet stay within ~0.22 m of the trunk centre even while turning.
  double corridor_half_width = 0.22;
  /// Highest rock allowed to reach into the corridor [m] (the paper's 6.5 cm).
  double corridor_max_height = 0.065;
  /// Radius of the rock-free start area around the start point [m].
  double start_clear_radius = 0.25;
  /// Largest gap between a kBesideCorridor rock's footprint and the corridor [m].
  double beside_band = 0.08;
  /// Smallest ratio b/a of a rock's semi-axes, in (0, 1].
  double min_aspect = 0.6;
  /// The ground between the rocks: a low rough field (0.5 cm peak-to-peak).
  RoughTerrainParams ground{
      .amplitude = 0.005, .feature_length = 0.04, .octaves = 2, .persistence = 0.5};
  /// The rock families, placed in this order.
  std::vector<RockClass> rock_classes = defaultRockClasses();

  /// Throws InputError naming the field when a value is out of range, or when a
  /// class that may reach into the corridor is taller than corridor_max_height.
  void validate() const;
};

/// One placed rock.
struct Rock {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< [m]
  double semi_major = 0.0;                           ///< a [m]
  double semi_minor = 0.0;                           ///< b [m]
  double yaw = 0.0;                                  ///< direction of a [rad]
  double height = 0.0;                               ///< peak height above z = 0 [m]
  int rock_class = 0;                                ///< index into rock_classes
};

/// The generated scene: heights and the layout an experiment needs.
struct RockyTerrain {
  HeightGrid heights;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< trunk start point [m]
  double start_heading = 0.0;                       ///< [rad]
  std::vector<Eigen::Vector2d> path;                ///< waypoints in the grid frame [m]
  double corridor_half_width = 0.0;                 ///< [m]
  std::vector<Rock> rocks;
};

/// Distance from `xy` to the polyline `path` [m] (to the point for a single
/// waypoint, +infinity for none).
[[nodiscard]] double distanceToPath(std::span<const Eigen::Vector2d> path,
                                    const Eigen::Vector2d& xy) noexcept;

/// Builds the scene over `geometry`. Throws InputError for bad parameters, when
/// the start area or the corridor does not fit in the grid, or when a rock
/// cannot be placed under its constraints in 1000 tries (area too small).
[[nodiscard]] RockyTerrain generateRockyTerrain(const GridGeometry& geometry,
                                                const RockyTerrainParams& params,
                                                std::uint64_t seed);

}  // namespace foothold
