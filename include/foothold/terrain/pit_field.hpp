// A pit field: level ground with round, foot-sized pits, the terrain where a
// foot that lands a little off falls in.
//
// The ground is z = 0. Each pit is a flat-bottomed cylinder: diameter
// uniform in [diameter_min, diameter_max], bottom at z = −depth, vertical
// walls; a cell is in a pit when its centre lies strictly inside the circle.
// Centres are uniform over the cell-centre span of the grid. Pits do not
// overlap: a pit is redrawn when its rim comes closer than min_wall to
// another pit's, so every pit is a separate foot-sized hole and not a
// trench. Pits are added until the fraction of cells in a pit reaches
// `coverage`. Nothing is cleared: the ground around a start pose has pits
// too. Every random number comes from one std::mt19937_64 seeded with
// `seed`; the same seed, geometry and parameters give a bit-identical grid.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Shape of the pit field. Lengths in metres.
struct PitFieldParams {
  double diameter_min = 0.02;  ///< smallest pit diameter (> 0)
  double diameter_max = 0.04;  ///< largest pit diameter, in [diameter_min, 1]
  double depth = 0.03;         ///< depth of every pit, in (0, 1]
  double coverage = 0.2;       ///< fraction of cells in a pit, in (0, 0.4]
  double min_wall = 0.005;     ///< least ground between two pits' rims, in [0, 1]

  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// One pit.
struct Pit {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< [m]
  double radius = 0.0;                               ///< [m]
};

/// The generated field.
struct PitField {
  HeightGrid heights;
  std::vector<Pit> pits;  ///< in placement order
};

/// The pit field over `geometry`. Throws InputError for bad parameters or
/// geometry, or when a pit finds no free place in 10000 tries (the coverage
/// is too high for the grid and min_wall).
[[nodiscard]] PitField generatePitField(const GridGeometry& geometry, const PitFieldParams& params,
                                        std::uint64_t seed);

}  // namespace foothold
