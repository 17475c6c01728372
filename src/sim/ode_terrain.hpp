// Internal to the sim module: a HeightGrid as an ODE height field.
//
// ODE's height field lies in its local X–Z plane with Y up, centred on its
// origin, with sample (i, j) — i along X, j along Z — at [i + j·widthSamples].
// foothold is z-up with cell (i, j) at x = origin_x + j·res, y = origin_y +
// i·res. The geom is rotated +90° about X (local Y → world z, local Z →
// world −y), so ODE's depth index j runs towards −y: grid row r is stored
// as ODE row rows − 1 − r, and grid column c as ODE column c. The
// height-field ray test in tests/sim checks this mapping cell by cell.
#pragma once

#include <ode/ode.h>

#include <Eigen/Core>
#include <vector>

#include "foothold/grid/grid.hpp"

namespace foothold::sim_detail {

class OdeTerrain {
 public:
  /// Builds the height field. InputError when the grid has fewer than 2 × 2
  /// cells or any unknown (NaN) or infinite height: the physics needs ground everywhere.
  explicit OdeTerrain(const HeightGrid& grid);
  ~OdeTerrain();
  OdeTerrain(const OdeTerrain&) = delete;
  OdeTerrain& operator=(const OdeTerrain&) = delete;

  [[nodiscard]] dGeomID geom() const noexcept { return geom_; }
  [[nodiscard]] const HeightGrid& grid() const noexcept { return grid_; }
  [[nodiscard]] double minHeight() const noexcept { return min_height_; }
  [[nodiscard]] double maxHeight() const noexcept { return max_height_; }
  /// Lowest and highest x, y covered by the height field (first and last cell centres) [m].
  [[nodiscard]] const Eigen::Vector2d& lower() const noexcept { return lower_; }
  [[nodiscard]] const Eigen::Vector2d& upper() const noexcept { return upper_; }
  /// Horizontal distance from `xy` to the nearest edge of the field; negative outside [m].
  [[nodiscard]] double distanceToEdge(const Eigen::Vector2d& xy) const noexcept;
  /// Height of the field's surface at `xy` [m]: ODE's triangulation of the
  /// cell (the surface the feet touch). NaN outside the field.
  [[nodiscard]] double surfaceHeight(const Eigen::Vector2d& xy) const noexcept;
  /// An upper bound of the surface height over the box [lo, hi] (x, y) [m]:
  /// the maximum over blocks of cells, for cheap "nothing can touch" tests.
  [[nodiscard]] double maxHeightIn(const Eigen::Vector2d& lo,
                                   const Eigen::Vector2d& hi) const noexcept;

 private:
  static constexpr int kBlock = 8;  // cells per side of a block-maximum cell
  HeightGrid grid_;
  std::vector<double> block_max_;  // row-major, block_rows_ × block_cols_
  int block_rows_ = 0;
  int block_cols_ = 0;
  std::vector<double> samples_;  // ODE order, kept alive for the geom
  dHeightfieldDataID data_ = nullptr;
  dGeomID geom_ = nullptr;
  double min_height_ = 0.0;
  double max_height_ = 0.0;
  Eigen::Vector2d lower_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d upper_ = Eigen::Vector2d::Zero();
};

}  // namespace foothold::sim_detail
