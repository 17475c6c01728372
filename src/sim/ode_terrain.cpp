#include "ode_terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold::sim_detail {

OdeTerrain::OdeTerrain(const HeightGrid& grid) : grid_(grid) {
  const int rows = grid.rows();
  const int cols = grid.cols();
  if (rows < 2 || cols < 2) {
    throw InputError("terrain: the simulator needs at least 2 x 2 cells, got " +
                     std::to_string(rows) + " x " + std::to_string(cols));
  }
  min_height_ = std::numeric_limits<double>::infinity();
  max_height_ = -min_height_;
  samples_.resize(grid.geometry().cellCount());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double z = grid(r, c);
      if (!std::isfinite(z)) {
        throw InputError("terrain: cell (" + std::to_string(r) + ", " + std::to_string(c) +
                         ") has no height (" + std::to_string(z) +
                         "); the simulator needs a complete terrain");
      }
      min_height_ = std::min(min_height_, z);
      max_height_ = std::max(max_height_, z);
      // ODE's depth index runs towards −y (see the header).
      samples_[static_cast<std::size_t>(c) +
               static_cast<std::size_t>(rows - 1 - r) * static_cast<std::size_t>(cols)] = z;
    }
  }
  // Block maxima over kBlock × kBlock cells, overlapping by one cell so that
  // every triangle of the field lies inside some block.
  block_rows_ = (rows - 2) / kBlock + 1;
  block_cols_ = (cols - 2) / kBlock + 1;
  block_max_.assign(static_cast<std::size_t>(block_rows_) * block_cols_,
                    -std::numeric_limits<double>::infinity());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      for (int br = std::max(0, (r - 1) / kBlock); br <= std::min(block_rows_ - 1, r / kBlock);
           ++br) {
        for (int bc = std::max(0, (c - 1) / kBlock); bc <= std::min(block_cols_ - 1, c / kBlock);
             ++bc) {
          double& m = block_max_[static_cast<std::size_t>(br) * block_cols_ + bc];
          m = std::max(m, grid(r, c));
        }
      }
    }
  }
  const double res = grid.resolution();
  const double width = (cols - 1) * res;
  const double depth = (rows - 1) * res;
  lower_ = grid.geometry().origin;
  upper_ = lower_ + Eigen::Vector2d(width, depth);

  data_ = dGeomHeightfieldDataCreate();
  // Thickness: a solid slab well below the lowest point, so that a foot
  // pushed deep into the ground is still pushed back up, not through.
  const double thickness = 1.0;
  dGeomHeightfieldDataBuildDouble(data_, samples_.data(), /*bCopyHeightData=*/0, width, depth, cols,
                                  rows, /*scale=*/1.0, /*offset=*/0.0, thickness,
                                  /*bWrap=*/0);
  dGeomHeightfieldDataSetBounds(data_, min_height_, max_height_);
  geom_ = dCreateHeightfield(nullptr, data_, /*bPlaceable=*/1);
  dMatrix3 rotation;
  dRFromAxisAndAngle(rotation, 1.0, 0.0, 0.0, 0.5 * std::numbers::pi);
  dGeomSetRotation(geom_, rotation);
  const Eigen::Vector2d centre = 0.5 * (lower_ + upper_);
  dGeomSetPosition(geom_, centre.x(), centre.y(), 0.0);
}

OdeTerrain::~OdeTerrain() {
  if (geom_ != nullptr) dGeomDestroy(geom_);
  if (data_ != nullptr) dGeomHeightfieldDataDestroy(data_);
}

double OdeTerrain::distanceToEdge(const Eigen::Vector2d& xy) const noexcept {
  return std::min(
      {xy.x() - lower_.x(), upper_.x() - xy.x(), xy.y() - lower_.y(), upper_.y() - xy.y()});
}

double OdeTerrain::maxHeightIn(const Eigen::Vector2d& lo,
                               const Eigen::Vector2d& hi) const noexcept {
  const double res = grid_.resolution();
  const double span = kBlock * res;
  const int c0 =
      std::clamp(static_cast<int>(std::floor((lo.x() - lower_.x()) / span)), 0, block_cols_ - 1);
  const int c1 =
      std::clamp(static_cast<int>(std::floor((hi.x() - lower_.x()) / span)), 0, block_cols_ - 1);
  const int r0 =
      std::clamp(static_cast<int>(std::floor((lo.y() - lower_.y()) / span)), 0, block_rows_ - 1);
  const int r1 =
      std::clamp(static_cast<int>(std::floor((hi.y() - lower_.y()) / span)), 0, block_rows_ - 1);
  double m = -std::numeric_limits<double>::infinity();
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c)
      m = std::max(m, block_max_[static_cast<std::size_t>(r) * block_cols_ + c]);
  }
  return m;
}

double OdeTerrain::surfaceHeight(const Eigen::Vector2d& xy) const noexcept {
  const double res = grid_.resolution();
  const double fx = (xy.x() - lower_.x()) / res;
  const double fy = (xy.y() - lower_.y()) / res;
  if (!(fx >= 0.0 && fy >= 0.0 && fx <= grid_.cols() - 1 && fy <= grid_.rows() - 1)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const int c = std::min(static_cast<int>(fx), grid_.cols() - 2);
  const int r = std::min(static_cast<int>(fy), grid_.rows() - 2);
  const double u = fx - c;
  const double v = fy - r;
  const double z00 = grid_(r, c);
  const double z10 = grid_(r, c + 1);  // +x
  const double z01 = grid_(r + 1, c);  // +y
  const double z11 = grid_(r + 1, c + 1);
  // ODE splits each cell along the diagonal from (c, r) to (c + 1, r + 1).
  if (u >= v) return z00 + u * (z10 - z00) + v * (z11 - z10);
  return z00 + v * (z01 - z00) + u * (z11 - z01);
}

}  // namespace foothold::sim_detail
