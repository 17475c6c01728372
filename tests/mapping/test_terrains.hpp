// Analytic terrains for the mapping tests: planes and boxes sampled onto a
// grid, with the closed forms the tests compare against.
#pragma once

#include <Eigen/Core>

#include "foothold/grid/grid.hpp"

namespace foothold::test {

/// Seed shared by the tests that draw noise.
inline constexpr unsigned kTestSeed = 20240611u;

/// rows × cols grid at `resolution` with cell (0, 0) at `origin`, every cell
/// at z = a·x + b·y + c.
inline HeightGrid planeTerrain(int rows, int cols, double resolution, double a, double b, double c,
                               const Eigen::Vector2d& origin = Eigen::Vector2d::Zero()) {
  GridGeometry g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = resolution;
  g.origin = origin;
  HeightGrid grid(g, 0.0);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const Eigen::Vector2d p = cellCentre(g, {i, j});
      grid(i, j) = a * p.x() + b * p.y() + c;
    }
  }
  return grid;
}

/// Raises every cell whose centre lies in [x0, x1] × [y0, y1] [m] to `height` [m].
inline void addBox(HeightGrid& grid, double x0, double x1, double y0, double y1, double height) {
  const GridGeometry& g = grid.geometry();
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d p = cellCentre(g, {i, j});
      if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) grid(i, j) = height;
    }
  }
}

}  // namespace foothold::test
