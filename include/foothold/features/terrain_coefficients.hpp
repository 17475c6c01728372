// Terrain coefficients K1..K4: what foothold knows about a candidate foothold.
//
// For a cell of an elevation map (Belter et al. 2010, §IV-C, eqs. 1–5;
// docs/features.md settles the open points):
//  - K1 = Σ (z_c − z_n) over the 8 neighbours [m]: > 0 on a top edge or bump,
//    < 0 in a hole, 0 on any plane;
//  - K2 = Σ |z_c − z_n| [m]: grows with slope and roughness;
//  - K3 = angle between the foot's touch-down motion f and the surface normal
//    n built from the 5 ring neighbours facing f (all 8 when f is vertical)
//    [rad, 0..π]; π on flat ground with f pointing straight down;
//  - K4 = horizontal distance from the cell centre to the nominal foothold [m].
// A coefficient that needs an unknown (NaN) height or a cell outside the map
// is NaN. The functions are pure and allocate nothing, so a controller can
// call them per step; the window and map variants write into caller-owned
// buffers.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// K1..K4 of one cell; NaN where undefined.
struct TerrainCoefficients {
  double k1 = 0.0;  ///< Σ (z_c − z_n) [m]
  double k2 = 0.0;  ///< Σ |z_c − z_n| [m]
  double k3 = 0.0;  ///< angle(f, n) [rad]
  double k4 = 0.0;  ///< distance to the nominal foothold [m]
};

/// K1 of `cell` (eq. 1) [m].
[[nodiscard]] double coefficientK1(const HeightGrid& map, CellIndex cell) noexcept;
/// K2 of `cell` (eq. 2) [m].
[[nodiscard]] double coefficientK2(const HeightGrid& map, CellIndex cell) noexcept;
/// K3 of `cell` for foot motion `foot_direction` in the map frame (eq. 3–4) [rad].
/// NaN when foot_direction is zero or not finite.
[[nodiscard]] double coefficientK3(const HeightGrid& map, CellIndex cell,
                                   const Eigen::Vector3d& foot_direction) noexcept;
/// K4 of `cell` for nominal foothold `nominal_xy` [m] (eq. 5) [m].
[[nodiscard]] double coefficientK4(const GridGeometry& geometry, CellIndex cell,
                                   const Eigen::Vector2d& nominal_xy) noexcept;

/// All four coefficients of one cell.
[[nodiscard]] TerrainCoefficients computeCoefficients(const HeightGrid& map, CellIndex cell,
                                                      const Eigen::Vector3d& foot_direction,
                                                      const Eigen::Vector2d& nominal_xy) noexcept;

/// K1..K4 (and the height) of a size × size block of map cells centred on the
/// cell that contains the nominal foothold; row-major, index r·size + c is map
/// cell (first.row + r, first.col + c). Cells off the map hold NaN.
struct FeatureWindow {
  CellIndex first;  ///< map cell of window entry (0, 0); may lie off the map
  int size = 0;     ///< cells per side (odd)
  std::vector<double> z, k1, k2, k3, k4;

  /// Sizes the buffers for `cells_per_side` (odd, ≥ 1; InputError otherwise).
  void resize(int cells_per_side);
  [[nodiscard]] CellIndex mapCell(int r, int c) const noexcept {
    return {first.row + r, first.col + c};
  }
};

/// Fills `window` (already resized; no allocation) around `nominal_xy`.
void computeWindowCoefficients(const HeightGrid& map, const Eigen::Vector2d& nominal_xy,
                               const Eigen::Vector3d& foot_direction, FeatureWindow& window);

/// K1..K4 for every cell of a map, as four grids on the map's geometry.
struct CoefficientMaps {
  HeightGrid k1, k2, k3, k4;
};

/// Computes every cell of `map`; `out` is (re)allocated only if its geometry differs.
void computeMapCoefficients(const HeightGrid& map, const Eigen::Vector3d& foot_direction,
                            const Eigen::Vector2d& nominal_xy, CoefficientMaps& out);

}  // namespace foothold
