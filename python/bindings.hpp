// Shared pieces of the Python module foothold._foothold: the Map type every
// binding passes around, and the numpy conversions.
//
// A Map owns its grids (the library's Grid<T>); numpy sees them through views
// whose base is the Map, so reading heights, passing a Map to a selector or
// computing its coefficients copies nothing. Only building a Map from an array
// copies, once, into the grid.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "foothold/grid/grid.hpp"
#include "foothold/selection/planner_spec.hpp"

namespace foothold::python {

namespace py = pybind11;

/// A height map with the optional layers of an elevation map.
struct Map {
  HeightGrid heights;                          ///< [m], NaN = unknown
  std::optional<CertaintyGrid> certainty;      ///< CAS count per cell, 0 = unknown
  std::optional<Grid<std::uint8_t>> inferred;  ///< 1 where the height was inferred
};

/// A C-contiguous float64 array (converted, and so copied, only when it is not one).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The grid of a 2-D array on `geometry`'s resolution and origin (rows and
/// columns from the array). InputError naming `what` unless it is 2-D.
[[nodiscard]] HeightGrid gridFromArray(const py::handle& array, double resolution,
                                       const Eigen::Vector2d& origin, const char* what);

/// A 2-D view of `grid`'s values, kept alive by `owner`.
template <typename T>
[[nodiscard]] py::array_t<T> gridView(Grid<T>& grid, const py::handle& owner) {
  return py::array_t<T>({grid.rows(), grid.cols()}, grid.values().data(), owner);
}

/// A 2-D array that takes over `grid` (no copy of its values).
template <typename T>
[[nodiscard]] py::array_t<T> gridArray(Grid<T>&& grid) {
  auto* owned = new Grid<T>(std::move(grid));
  py::capsule owner(owned, [](void* p) { delete static_cast<Grid<T>*>(p); });
  return py::array_t<T>({owned->rows(), owned->cols()}, owned->values().data(), owner);
}

/// (x, y) from a sequence of two finite numbers; InputError naming `what`.
[[nodiscard]] Eigen::Vector2d toVector2(const py::handle& value, const char* what);
/// (x, y, z) from a sequence of three finite numbers; InputError naming `what`.
[[nodiscard]] Eigen::Vector3d toVector3(const py::handle& value, const char* what);
/// The path of a str or os.PathLike.
[[nodiscard]] std::string toPath(const py::handle& value);
/// The planner a Python value names: a DecisionSurface or SlipModel object,
/// or what `--planner` accepts (a name or a model file path).
[[nodiscard]] PlannerSpec plannerSpec(const py::object& planner);

void bindMap(py::module_& m);
void bindTerrain(py::module_& m);
void bindFeatures(py::module_& m);
void bindMapping(py::module_& m);
void bindLearning(py::module_& m);
void bindSelection(py::module_& m);
void bindWalk(py::module_& m);

}  // namespace foothold::python
