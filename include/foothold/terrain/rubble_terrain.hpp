// Dense rubble: rounded rocks of a few centimetres covering most of the
// ground, the terrain where almost every foothold is on a curved flank.
//
// A rock is a half-ellipsoid z = h·√(1 − (u/a)² − (v/b)²), as in the rocky
// mock-up (rocky_terrain.hpp): footprint diameter d = 2a uniform in
// [diameter_min, diameter_max], b = a·uniform[min_aspect, 1], random yaw, and
// height h = d·uniform[height_ratio_min, height_ratio_max]. Centres are
// uniform over the grid widened by diameter_max/2 on every side, so the edges
// are as covered as the middle. Rocks are added until the fraction of cells
// inside at least one footprint reaches `coverage`; the heights are the
// maximum of a low rough ground field and all rocks (rocks rest at z = 0 and
// do not stack). Nothing is cleared: the ground around a start pose is
// rubble too. Every random number comes from one std::mt19937_64 seeded with
// `seed`; the same seed, geometry and parameters give a bit-identical grid.
#pragma once

#include <cstdint>

#include "foothold/grid/grid.hpp"
#include "foothold/terrain/rough_terrain.hpp"

namespace foothold {

/// Shape of the rubble. Lengths in metres.
struct RubbleParams {
  double diameter_min = 0.03;  ///< smallest footprint diameter 2a (> 0)
  double diameter_max = 0.09;  ///< largest footprint diameter, in [diameter_min, 1]
  /// Height over footprint diameter: 0 < height_ratio_min ≤ height_ratio_max ≤ 1.
  double height_ratio_min = 0.3;
  double height_ratio_max = 0.5;  ///< see height_ratio_min
  double min_aspect = 0.6;        ///< smallest b/a, in (0, 1]
  double coverage = 0.75;         ///< fraction of cells under a rock, in (0, 0.95]
  /// The ground between the rocks: a low rough field (0.5 cm peak-to-peak).
  RoughTerrainParams ground{
      .amplitude = 0.005, .feature_length = 0.04, .octaves = 2, .persistence = 0.5};

  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// The rubble over `geometry`. Throws InputError for bad parameters or
/// geometry, or when the coverage is not reached with a million rocks.
[[nodiscard]] HeightGrid generateRubbleTerrain(const GridGeometry& geometry,
                                               const RubbleParams& params, std::uint64_t seed);

}  // namespace foothold
