// Random rough ground: the terrain the robot walks on while it collects
// slippage data with random footholds (paper §V-A, first strategy) and on which
// the Fig. 7 comparisons run.
//
// The field is fractal value noise: each octave k holds uniform random values
// on a square lattice of spacing feature_length / 2^k (with a random lattice
// offset), interpolated with the quintic fade 6t⁵ − 15t⁴ + 10t³ (C²-smooth
// bumps). The octaves are summed with weights persistence^k and the sum is
// rescaled so that the heights on the grid span exactly [0, amplitude]. The
// draws come from one std::mt19937_64 seeded with `seed`: the same seed, geometry
// and parameters give a bit-identical grid.
#pragma once

#include <cstdint>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Shape of the random rough field.
struct RoughTerrainParams {
  /// Peak-to-peak height [m], in (0, 0.5]: the heights span exactly [0, amplitude].
  double amplitude = 0.03;
  /// Lattice spacing of the coarsest octave [m] (> 0): the size of the largest bumps.
  double feature_length = 0.08;
  /// Number of octaves, in [1, 8]; each halves the lattice spacing.
  int octaves = 3;
  /// Weight ratio of successive octaves, in (0, 1].
  double persistence = 0.5;

  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// A rough field over `geometry`, reproducible from `seed`. A grid of a single
/// cell, or a field that happens to be constant, is all zero. Throws InputError
/// for bad parameters or geometry, or when the finest lattice would exceed
/// kMaxGridCells nodes.
[[nodiscard]] HeightGrid generateRoughTerrain(const GridGeometry& geometry,
                                              const RoughTerrainParams& params, std::uint64_t seed);

}  // namespace foothold
