// Comparing a built elevation map with the true terrain.
//
// Simulation knows the terrain the sensor scanned, so the map's quality can be
// measured: height errors over the cells the map knows, and how much of an
// area of interest it knows. Used by `foothold scan` and by the tests that
// check the paper's accuracy claim (errors below 10 % of an object's height).
#pragma once

#include <cstddef>
#include <cstdint>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Height errors of a map against the truth over the compared cells.
struct MapErrorStats {
  std::size_t compared_cells = 0;  ///< cells known in the map and in the truth (and in the mask)
  double rms_error = 0.0;          ///< root mean square of map − truth [m]; NaN if no cell
  double max_error = 0.0;          ///< largest |map − truth| [m]; NaN if no cell
  double p95_error = 0.0;          ///< 95th percentile of |map − truth| [m]; NaN if no cell
  double mean_error = 0.0;         ///< mean of map − truth (bias) [m]; NaN if no cell
};

/// Errors over the cells where both `map` and `truth` are finite and, when
/// `mask` is given, mask ≠ 0. All grids must share one geometry (InputError).
[[nodiscard]] MapErrorStats compareWithTruth(const HeightGrid& map, const HeightGrid& truth,
                                             const Grid<std::uint8_t>* mask = nullptr);

/// Fraction of the cells with mask ≠ 0 whose map height is known; NaN when
/// the mask is empty. Grids must share one geometry (InputError).
[[nodiscard]] double knownFraction(const HeightGrid& map, const Grid<std::uint8_t>& mask);

}  // namespace foothold
