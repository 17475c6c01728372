// foothold.coefficients and foothold.descriptors: K1..K4 and the terrain
// descriptors of every cell of a map, as 2-D arrays on the map's grid.
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "foothold/core/error.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/grid/certainty_grid.hpp"

namespace foothold::python {
namespace {

py::dict coefficients(const Map& map, const py::object& foot_dir, const py::object& nominal) {
  const Eigen::Vector3d f = toVector3(foot_dir, "foot_dir");
  if (f.isZero(0.0)) {
    throw InputError("foot_dir: the foot motion must be a non-zero vector, got " +
                     std::string(py::str(py::repr(foot_dir))));
  }
  const Eigen::Vector2d n = toVector2(nominal, "nominal");
  CoefficientMaps k;
  {
    py::gil_scoped_release release;
    computeMapCoefficients(map.heights, f, n, k);
  }
  py::dict out;
  out["K1"] = gridArray(std::move(k.k1));
  out["K2"] = gridArray(std::move(k.k2));
  out["K3"] = gridArray(std::move(k.k3));
  out["K4"] = gridArray(std::move(k.k4));
  return out;
}

py::dict descriptors(const Map& map, const py::object& certainty, double foot_radius,
                     int plane_half_width, double edge_threshold, double edge_max_distance) {
  TerrainDescriptorParams params;
  params.foot_radius = foot_radius;
  params.plane_half_width = plane_half_width;
  params.edge_threshold = edge_threshold;
  params.edge_max_distance = edge_max_distance;
  params.validate();
  // certainty: None = the map's own layer (if any), False = none, or an array.
  CertaintyGrid given;
  const CertaintyGrid* grid = nullptr;
  if (certainty.is_none()) {
    if (map.certainty) grid = &*map.certainty;
  } else if (!(py::isinstance<py::bool_>(certainty) && !certainty.cast<bool>())) {
    given = certaintyFromValues(gridFromArray(certainty, map.heights.resolution(),
                                              map.heights.geometry().origin, "certainty"),
                                "certainty");
    grid = &given;
  }
  auto block = std::make_unique<DescriptorBlock>();
  {
    py::gil_scoped_release release;
    DescriptorWorkspace workspace;
    computeDescriptorMap(map.heights, grid, params, workspace, *block);
  }
  const py::ssize_t rows = block->rows;
  const py::ssize_t cols = block->cols;
  DescriptorBlock* owned = block.release();
  py::capsule owner(owned, [](void* p) { delete static_cast<DescriptorBlock*>(p); });
  const py::array_t<double> all({static_cast<py::ssize_t>(kDescriptorCount), rows, cols},
                                owned->values.data(), owner);
  py::dict out;
  for (std::size_t d = 0; d < kDescriptorCount; ++d) {
    out[py::str(std::string(descriptorNames()[d]))] = py::object(all[py::int_(d)]);
  }
  return out;
}

}  // namespace

void bindFeatures(py::module_& m) {
  m.def("coefficients", &coefficients, py::arg("map"), py::kw_only(),
        py::arg("foot_dir") = py::make_tuple(0.0, 0.0, -1.0), py::arg("nominal"),
        "The terrain coefficients of every cell of `map`, as `foothold features` computes "
        "them: a dict of 2-D arrays K1, K2 [m] (sums of z_c - z_n and |z_c - z_n| over the 8 "
        "neighbours), K3 [rad] (angle between the foot motion foot_dir = (fx, fy, fz) and "
        "the surface normal) and K4 [m] (distance to the nominal foothold (x, y)); NaN where "
        "undefined.");
  TerrainDescriptorParams defaults;
  m.def("descriptors", &descriptors, py::arg("map"), py::kw_only(),
        py::arg("certainty") = py::none(), py::arg("foot_radius") = defaults.foot_radius,
        py::arg("plane_half_width") = defaults.plane_half_width,
        py::arg("edge_threshold") = defaults.edge_threshold,
        py::arg("edge_max_distance") = defaults.edge_max_distance,
        "The terrain descriptors of every cell of `map` (k1_3x3, k2_3x3, k1_5x5, k2_5x5, "
        "k1_9x9, k2_9x9, drop_foot, rise_foot, drop_r15mm, rise_r15mm, drop_r30mm, rise_r30mm, "
        "slope, plane_rms, edge_distance, certainty; docs/features.md \"Descriptors\"), as a "
        "dict of 2-D arrays. certainty: None uses the map's certainty layer if it has one, "
        "False none (certainty 0), or an array of the map's shape.");
  m.def("descriptor_names", [] {
    std::vector<std::string> names;
    for (const std::string_view name : descriptorNames())
      names.emplace_back(name);
    return names;
  });
}

}  // namespace foothold::python
