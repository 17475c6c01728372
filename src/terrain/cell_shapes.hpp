// Private to the terrain module: the loops that visit the cells under an
// ellipse or a rotated rectangle (rocks, pits, blocks, stones), and the area
// over which the scattering generators place their features.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "foothold/grid/grid.hpp"

namespace foothold::cell_shapes {

/// Calls visit(row, col, rho2) for every cell whose centre lies strictly
/// inside the ellipse (u/a)² + (v/b)² < 1 around `centre`, u along `yaw` and
/// a ≥ b; rho2 is the left-hand side. The loop covers only the ellipse's
/// bounding square of half-side a, clipped to the grid.
template <typename Visit>
void forEachCellInEllipse(const GridGeometry& g, const Eigen::Vector2d& centre, double a, double b,
                          double yaw, Visit&& visit) {
  const int i0 =
      std::max(0, static_cast<int>(std::floor((centre.y() - a - g.origin.y()) / g.resolution)));
  const int i1 = std::min(
      g.rows - 1, static_cast<int>(std::ceil((centre.y() + a - g.origin.y()) / g.resolution)));
  const int j0 =
      std::max(0, static_cast<int>(std::floor((centre.x() - a - g.origin.x()) / g.resolution)));
  const int j1 = std::min(
      g.cols - 1, static_cast<int>(std::ceil((centre.x() + a - g.origin.x()) / g.resolution)));
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double inv_a2 = 1.0 / (a * a);
  const double inv_b2 = 1.0 / (b * b);
  for (int i = i0; i <= i1; ++i) {
    const double dy = g.origin.y() + i * g.resolution - centre.y();
    for (int j = j0; j <= j1; ++j) {
      const double dx = g.origin.x() + j * g.resolution - centre.x();
      const double u = c * dx + s * dy;
      const double v = -s * dx + c * dy;
      const double rho2 = u * u * inv_a2 + v * v * inv_b2;
      if (rho2 >= 1.0) continue;
      visit(i, j, rho2);
    }
  }
}

/// Calls visit(row, col) for every cell whose centre lies in the rectangle
/// |u| < half_size.x(), |v| < half_size.y() around `centre`, u along `yaw`.
template <typename Visit>
void forEachCellInRectangle(const GridGeometry& g, const Eigen::Vector2d& centre,
                            const Eigen::Vector2d& half_size, double yaw, Visit&& visit) {
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double reach_x = std::abs(c) * half_size.x() + std::abs(s) * half_size.y();
  const double reach_y = std::abs(s) * half_size.x() + std::abs(c) * half_size.y();
  const int i0 = std::max(
      0, static_cast<int>(std::floor((centre.y() - reach_y - g.origin.y()) / g.resolution)));
  const int i1 =
      std::min(g.rows - 1,
               static_cast<int>(std::ceil((centre.y() + reach_y - g.origin.y()) / g.resolution)));
  const int j0 = std::max(
      0, static_cast<int>(std::floor((centre.x() - reach_x - g.origin.x()) / g.resolution)));
  const int j1 =
      std::min(g.cols - 1,
               static_cast<int>(std::ceil((centre.x() + reach_x - g.origin.x()) / g.resolution)));
  for (int i = i0; i <= i1; ++i) {
    const double dy = g.origin.y() + i * g.resolution - centre.y();
    for (int j = j0; j <= j1; ++j) {
      const double dx = g.origin.x() + j * g.resolution - centre.x();
      if (std::abs(c * dx + s * dy) < half_size.x() && std::abs(-s * dx + c * dy) < half_size.y()) {
        visit(i, j);
      }
    }
  }
}

/// Where a scattering generator (blocks, rubble, pits) puts its feature
/// centres, and how many cells the features must cover.
struct ScatterArea {
  Eigen::Vector2d low, high;  ///< corners of the centres' box [m]
  std::size_t target_cells = 0;
};

/// The box of the map's cell centres widened by `margin` on every side, and
/// ceil(coverage · cell count).
inline ScatterArea scatterArea(const GridGeometry& geometry, double margin, double coverage) {
  ScatterArea area;
  area.low = geometry.origin - Eigen::Vector2d::Constant(margin);
  area.high = geometry.origin +
              geometry.resolution * Eigen::Vector2d(geometry.cols - 1, geometry.rows - 1) +
              Eigen::Vector2d::Constant(margin);
  area.target_cells =
      static_cast<std::size_t>(std::ceil(coverage * static_cast<double>(geometry.cellCount())));
  return area;
}

}  // namespace foothold::cell_shapes
