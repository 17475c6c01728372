#include "foothold/grid/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"

namespace foothold {

void GridGeometry::validate() const {
  if (rows <= 0 || cols <= 0) {
    throw InputError("grid must have at least one row and one column, got " + std::to_string(rows) +
                     " x " + std::to_string(cols));
  }
  if (cellCount() > kMaxGridCells) {
    throw InputError("grid of " + std::to_string(rows) + " x " + std::to_string(cols) +
                     " cells exceeds the limit of " + std::to_string(kMaxGridCells) + " cells");
  }
  if (!std::isfinite(resolution) || resolution <= 0.0 || resolution > kMaxGridResolution) {
    throw InputError("grid resolution must be in (0, " + std::to_string(kMaxGridResolution) +
                     "] m, got " + std::to_string(resolution));
  }
  if (!origin.allFinite()) throw InputError("grid origin must be finite");
  const Eigen::Vector2d far_corner = origin + resolution * Eigen::Vector2d(cols - 1, rows - 1);
  if (origin.cwiseAbs().maxCoeff() > kMaxGridCoordinate ||
      far_corner.cwiseAbs().maxCoeff() > kMaxGridCoordinate) {
    throw InputError("grid cells must lie within " + std::to_string(kMaxGridCoordinate) +
                     " m of the world origin");
  }
}

bool GridGeometry::sameAs(const GridGeometry& other) const noexcept {
  constexpr double kTolerance = 1e-9;
  return rows == other.rows && cols == other.cols &&
         std::abs(resolution - other.resolution) < kTolerance &&
         (origin - other.origin).cwiseAbs().maxCoeff() < kTolerance;
}

std::optional<CellIndex> cellContaining(const GridGeometry& g, const Eigen::Vector2d& xy) noexcept {
  // Cell (i, j) covers [centre - res/2, centre + res/2) on each axis.
  const double fx = (xy.x() - g.origin.x()) / g.resolution + 0.5;
  const double fy = (xy.y() - g.origin.y()) / g.resolution + 0.5;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < g.cols && fy < g.rows)) return std::nullopt;
  return CellIndex{static_cast<int>(fy), static_cast<int>(fx)};
}

double interpolateHeight(const HeightGrid& grid, const Eigen::Vector2d& xy) noexcept {
  const GridGeometry& g = grid.geometry();
  // A point given as a cell centre may land a rounding error outside the
  // span; accept it and clamp, so the last row and column stay reachable.
  constexpr double kSlack = 1e-9;
  double u = (xy.x() - g.origin.x()) / g.resolution;  // continuous column
  double v = (xy.y() - g.origin.y()) / g.resolution;  // continuous row
  if (!(u >= -kSlack && v >= -kSlack && u <= g.cols - 1 + kSlack && v <= g.rows - 1 + kSlack)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  u = std::clamp(u, 0.0, static_cast<double>(g.cols - 1));
  v = std::clamp(v, 0.0, static_cast<double>(g.rows - 1));
  // Clamp the lower corner so that a point on the last row or column uses
  // the last interval with weight 1 on its far corner.
  const int j0 = std::min(static_cast<int>(u), std::max(g.cols - 2, 0));
  const int i0 = std::min(static_cast<int>(v), std::max(g.rows - 2, 0));
  const int j1 = std::min(j0 + 1, g.cols - 1);
  const int i1 = std::min(i0 + 1, g.rows - 1);
  const double a = u - j0;
  const double b = v - i0;
  const double z00 = grid(i0, j0), z01 = grid(i0, j1), z10 = grid(i1, j0), z11 = grid(i1, j1);
  // Skip a corner whose weight is zero so a NaN there does not spoil an
  // exact hit on a known cell.
  auto term = [](double w, double z) { return w == 0.0 ? 0.0 : w * z; };
  return term((1 - a) * (1 - b), z00) + term(a * (1 - b), z01) + term((1 - a) * b, z10) +
         term(a * b, z11);
}

}  // namespace foothold
