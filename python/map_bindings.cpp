// foothold.Map: a height map (and, from the sensor, its certainty and
// inferred layers) as numpy views, with the library's map files.
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/certainty_grid.hpp"
#include "foothold/grid/map_io.hpp"

namespace foothold::python {
namespace {

// NAME.csv → NAME.certainty.csv: where `foothold scan` puts the certainty grid.
std::filesystem::path certaintyPath(const std::filesystem::path& path) {
  std::filesystem::path result = path;
  result.replace_filename(path.stem().string() + ".certainty" + path.extension().string());
  return result;
}

Grid<double> layerFromArray(const Map& map, const py::handle& array, const char* what) {
  HeightGrid layer =
      gridFromArray(array, map.heights.resolution(), map.heights.geometry().origin, what);
  if (!layer.geometry().sameAs(map.heights.geometry())) {
    throw InputError(std::string(what) + ": " + std::to_string(layer.rows()) + " x " +
                     std::to_string(layer.cols()) + " cells, the heights " +
                     std::to_string(map.heights.rows()) + " x " +
                     std::to_string(map.heights.cols()));
  }
  return layer;
}

void setCertainty(Map& map, const py::object& certainty) {
  if (certainty.is_none()) {
    map.certainty.reset();
    return;
  }
  map.certainty = certaintyFromValues(layerFromArray(map, certainty, "certainty"), "certainty");
}

void setInferred(Map& map, const py::object& inferred) {
  if (inferred.is_none()) {
    map.inferred.reset();
    return;
  }
  const Grid<double> values = layerFromArray(map, inferred, "inferred");
  Grid<std::uint8_t> mask(values.geometry(), 0);
  for (std::size_t i = 0; i < mask.values().size(); ++i) {
    mask.values()[i] = values.values()[i] != 0.0 ? 1 : 0;
  }
  map.inferred = std::move(mask);
}

Map loadMap(const py::object& path, std::optional<double> resolution, const py::object& origin,
            const py::object& certainty) {
  MapLoadOptions options;
  options.resolution = resolution;
  if (!origin.is_none()) options.origin = toVector2(origin, "origin");
  Map map{loadHeightGrid(toPath(path), options), std::nullopt, std::nullopt};
  if (!certainty.is_none()) {
    map.certainty = loadCertaintyGrid(toPath(certainty), map.heights.geometry(), "certainty");
  }
  return map;
}

void saveMap(const Map& map, const py::object& path) {
  const std::filesystem::path file = toPath(path);
  saveHeightGrid(map.heights, file);
  if (map.certainty) saveHeightGrid(certaintyAsValues(*map.certainty), certaintyPath(file));
}

py::tuple origin(const Map& map) {
  const Eigen::Vector2d& o = map.heights.geometry().origin;
  return py::make_tuple(o.x(), o.y());
}

}  // namespace

void bindMap(py::module_& m) {
  py::class_<Map>(m, "Map", R"(A height map on a regular grid.

Cell (i, j) -- row i, column j of `heights` -- is centred at
x = origin[0] + j * resolution, y = origin[1] + i * resolution: rows run
along y, columns along x, so heights[i, j] is the height at (x[j], y[i]).
Heights are metres; NaN means unknown. A map from the sensor also carries
`certainty` (the CAS filter's count per cell, 0 = unknown or inferred) and
`inferred` (True where the filter filled a hole from the neighbours).

Building a Map copies the array once; `heights`, `certainty` and `inferred`
are views of the map's own grids (writable), so reading them or passing the
map to foothold's functions copies nothing.)")
      .def(py::init([](const py::object& heights, double resolution, const py::object& origin,
                       const py::object& certainty, const py::object& inferred) {
             Map map{gridFromArray(heights, resolution, toVector2(origin, "origin"), "heights"),
                     std::nullopt, std::nullopt};
             setCertainty(map, certainty);
             setInferred(map, inferred);
             return map;
           }),
           py::arg("heights"), py::kw_only(), py::arg("resolution") = 0.005,
           py::arg("origin") = py::make_tuple(0.0, 0.0), py::arg("certainty") = py::none(),
           py::arg("inferred") = py::none(),
           "heights: 2-D array [m] (rows along y, columns along x; NaN = unknown); resolution: "
           "cell side [m]; origin: centre (x, y) of cell (0, 0) [m]; certainty, inferred: "
           "optional layers of the same shape.")
      .def_static("load", &loadMap, py::arg("path"), py::kw_only(),
                  py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
                  py::arg("certainty") = py::none(),
                  "Loads a .csv or 16-bit .png height map with its YAML sidecar "
                  "(resolution, origin; for PNG the height range). resolution and origin "
                  "override the sidecar. certainty: path of a certainty grid of the map's "
                  "shape (as `foothold scan` writes NAME.certainty.csv).")
      .def("save", &saveMap, py::arg("path"),
           "Writes the heights as .csv or 16-bit .png (by extension) with the YAML "
           "sidecar, atomically; a map with a certainty layer also writes it as "
           "NAME.certainty.EXT, as `foothold scan` does.")
      .def_property(
          "heights", [](py::object self) { return gridView(self.cast<Map&>().heights, self); },
          [](Map& map, const py::object& values) {
            const Grid<double> grid = layerFromArray(map, values, "heights");
            std::copy(grid.values().begin(), grid.values().end(), map.heights.values().begin());
          },
          "Heights [m], rows x cols (a view; NaN = unknown).")
      .def_property(
          "certainty",
          [](py::object self) -> py::object {
            Map& map = self.cast<Map&>();
            if (!map.certainty) return py::none();
            return gridView(*map.certainty, self);
          },
          &setCertainty,
          "Certainty per cell, CAS counts as uint8 (a view), or None. Set from any array of "
          "whole numbers in [0, 255]; NaN reads as 0.")
      .def_property(
          "inferred",
          [](py::object self) -> py::object {
            Map& map = self.cast<Map&>();
            if (!map.inferred) return py::none();
            return gridView(*map.inferred, self).attr("view")("bool");
          },
          &setInferred, "True where the height was inferred, not measured (a view), or None.")
      .def_property_readonly("resolution", [](const Map& map) { return map.heights.resolution(); })
      .def_property_readonly("origin", &origin, "Centre (x, y) of cell (0, 0) [m].")
      .def_property_readonly(
          "shape",
          [](const Map& map) { return py::make_tuple(map.heights.rows(), map.heights.cols()); })
      .def_property_readonly(
          "x",
          [](const Map& map) {
            py::array_t<double> x(map.heights.cols());
            for (int j = 0; j < map.heights.cols(); ++j) {
              x.mutable_at(j) = cellCentre(map.heights.geometry(), {0, j}).x();
            }
            return x;
          },
          "x [m] of the cell centres of each column.")
      .def_property_readonly(
          "y",
          [](const Map& map) {
            py::array_t<double> y(map.heights.rows());
            for (int i = 0; i < map.heights.rows(); ++i) {
              y.mutable_at(i) = cellCentre(map.heights.geometry(), {i, 0}).y();
            }
            return y;
          },
          "y [m] of the cell centres of each row.")
      .def_property_readonly(
          "extent",
          [](const Map& map) {
            const GridGeometry& g = map.heights.geometry();
            const double h = 0.5 * g.resolution;
            return py::make_tuple(g.origin.x() - h, g.origin.x() + (g.cols - 1) * g.resolution + h,
                                  g.origin.y() - h, g.origin.y() + (g.rows - 1) * g.resolution + h);
          },
          "(x_min, x_max, y_min, y_max) of the cells' edges [m]: matplotlib's imshow extent "
          "with origin='lower'.")
      .def(
          "cell_centre",
          [](const Map& map, int row, int col) {
            const Eigen::Vector2d c = cellCentre(map.heights.geometry(), {row, col});
            return py::make_tuple(c.x(), c.y());
          },
          py::arg("row"), py::arg("col"), "Centre (x, y) [m] of cell (row, col).")
      .def(
          "cell_at",
          [](const Map& map, double x, double y) -> py::object {
            const auto cell = cellContaining(map.heights.geometry(), {x, y});
            if (!cell) return py::none();
            return py::make_tuple(cell->row, cell->col);
          },
          py::arg("x"), py::arg("y"), "(row, col) of the cell containing (x, y) [m], or None.")
      .def(
          "height_at",
          [](const Map& map, double x, double y) {
            return interpolateHeight(map.heights, {x, y});
          },
          py::arg("x"), py::arg("y"),
          "Bilinear height [m] at (x, y) between cell centres; NaN outside or next to "
          "unknown cells.")
      .def(
          "copy", [](const Map& map) { return Map(map); }, "An independent copy.")
      .def("__repr__", [](const Map& map) {
        const GridGeometry& g = map.heights.geometry();
        std::string layers;
        if (map.certainty) layers += ", certainty";
        if (map.inferred) layers += ", inferred";
        return "<foothold.Map " + std::to_string(g.rows) + " x " + std::to_string(g.cols) +
               " cells (rows x cols), resolution " +
               std::string(py::str(py::float_(g.resolution))) + " m, origin (" +
               std::string(py::str(py::float_(g.origin.x()))) + ", " +
               std::string(py::str(py::float_(g.origin.y()))) + ")" + layers + ">";
      });
}

}  // namespace foothold::python
