// Regular 2-D grids over the ground plane: the shape every foothold map has.
//
// A grid is rows × cols cells of side `resolution` metres. Cell (i, j) — row i,
// column j — has its centre at x = origin_x + j·res, y = origin_y + i·res
// (docs/design.md "Conventions"), so rows run along y and columns along x, and
// a CSV map's line i is row i. Heights are metres, NaN means unknown. The
// geometry is a plain value (GridGeometry) with stateless cell arithmetic,
// shared by the several layers (elevation, certainty, features) that describe
// one area, as in grid_map.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace foothold {

/// Largest number of cells a grid may have (64 M cells, 512 MB of doubles):
/// a file or a parameter asking for more is treated as malformed input.
inline constexpr std::size_t kMaxGridCells = 64u * 1024u * 1024u;

/// Largest cell side [m] and largest distance of any cell from the world
/// origin [m]: beyond these a map is not a terrain map a robot steps on, and
/// coordinates lose the millimetres foothold selection works in.
inline constexpr double kMaxGridResolution = 100.0;
inline constexpr double kMaxGridCoordinate = 1e6;

/// Row/column address of a cell.
struct CellIndex {
  int row = 0;
  int col = 0;
  bool operator==(const CellIndex&) const = default;
};

/// Shape and placement of a grid.
struct GridGeometry {
  int rows = 0;                                      ///< number of rows (along y)
  int cols = 0;                                      ///< number of columns (along x)
  double resolution = 0.005;                         ///< cell side [m]
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< centre of cell (0, 0) [m]

  /// Throws InputError unless rows, cols > 0, rows·cols ≤ kMaxGridCells,
  /// resolution is in (0, kMaxGridResolution] and every cell centre lies
  /// within kMaxGridCoordinate of the world origin on each axis.
  void validate() const;
  [[nodiscard]] std::size_t cellCount() const noexcept {
    return static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  }
  [[nodiscard]] bool contains(CellIndex c) const noexcept {
    return c.row >= 0 && c.row < rows && c.col >= 0 && c.col < cols;
  }
  /// Width (x) and height (y) covered by the cells [m].
  [[nodiscard]] Eigen::Vector2d extent() const noexcept {
    return {cols * resolution, rows * resolution};
  }
  /// Same shape, resolution and origin (to 1e-9 m).
  [[nodiscard]] bool sameAs(const GridGeometry& other) const noexcept;
};

/// Centre of cell `c` in metres (no bounds check).
[[nodiscard]] inline Eigen::Vector2d cellCentre(const GridGeometry& g, CellIndex c) noexcept {
  return {g.origin.x() + c.col * g.resolution, g.origin.y() + c.row * g.resolution};
}

/// Cell whose square contains point `xy` [m], or nullopt when outside.
[[nodiscard]] std::optional<CellIndex> cellContaining(const GridGeometry& g,
                                                      const Eigen::Vector2d& xy) noexcept;

/// Dense row-major grid of values of type T sharing one GridGeometry.
template <typename T>
class Grid {
 public:
  Grid() = default;
  /// Allocates geometry.cellCount() cells set to `fill`; validates the geometry.
  explicit Grid(const GridGeometry& geometry, T fill = T{}) : geometry_(geometry) {
    geometry_.validate();
    values_.assign(geometry_.cellCount(), fill);
  }

  [[nodiscard]] const GridGeometry& geometry() const noexcept { return geometry_; }
  [[nodiscard]] int rows() const noexcept { return geometry_.rows; }
  [[nodiscard]] int cols() const noexcept { return geometry_.cols; }
  [[nodiscard]] double resolution() const noexcept { return geometry_.resolution; }
  [[nodiscard]] bool empty() const noexcept { return values_.empty(); }

  /// Unchecked access; the hot loops use this.
  [[nodiscard]] T& operator()(int row, int col) noexcept {
    return values_[static_cast<std::size_t>(row) * geometry_.cols + col];
  }
  [[nodiscard]] const T& operator()(int row, int col) const noexcept {
    return values_[static_cast<std::size_t>(row) * geometry_.cols + col];
  }
  [[nodiscard]] T& operator()(CellIndex c) noexcept { return (*this)(c.row, c.col); }
  [[nodiscard]] const T& operator()(CellIndex c) const noexcept { return (*this)(c.row, c.col); }

  /// Checked access: throws std::out_of_range naming the index.
  [[nodiscard]] T& at(CellIndex c) {
    checkIndex(c);
    return (*this)(c);
  }
  [[nodiscard]] const T& at(CellIndex c) const {
    checkIndex(c);
    return (*this)(c);
  }

  /// All values, row-major (row i occupies [i·cols, (i+1)·cols)).
  [[nodiscard]] std::span<T> values() noexcept { return values_; }
  [[nodiscard]] std::span<const T> values() const noexcept { return values_; }

  void fill(T value) { std::fill(values_.begin(), values_.end(), value); }

 private:
  void checkIndex(CellIndex c) const {
    if (!geometry_.contains(c)) {
      throw std::out_of_range("cell (" + std::to_string(c.row) + ", " + std::to_string(c.col) +
                              ") outside a " + std::to_string(geometry_.rows) + " x " +
                              std::to_string(geometry_.cols) + " grid");
    }
  }

  GridGeometry geometry_{};
  std::vector<T> values_;
};

/// Terrain or elevation heights [m]; NaN = unknown.
using HeightGrid = Grid<double>;

/// How often a map cell's height was measured consistently (the CAS count of
/// an elevation map, 0 = unknown or inferred, at most 255): one type from the
/// map, which keeps it, to the planners and descriptors, which read it.
using CertaintyGrid = Grid<std::uint8_t>;

/// Bilinear interpolation of the heights at `xy` [m] between cell centres.
/// NaN outside the span of cell centres or when a corner used is NaN.
[[nodiscard]] double interpolateHeight(const HeightGrid& grid, const Eigen::Vector2d& xy) noexcept;

}  // namespace foothold
