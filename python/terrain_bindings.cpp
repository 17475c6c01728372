// foothold.terrain and foothold.scene: the terrain generators and the
// terrain families, with the names and knobs of `foothold terrain`.
#include <pybind11/stl.h>

#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_family.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "foothold/terrain/terrain_kind.hpp"

namespace foothold::python {
namespace {

struct Knobs {
  std::optional<double> height;
  std::optional<double> yaw_deg;
  py::object size_m;
  std::optional<double> resolution;
  py::object origin;
  py::object centre;
  std::optional<double> feature_size;
};

Map familyMap(const std::string& family, std::uint64_t seed, const Knobs& knobs) {
  // A family's scene is fixed by its name and seed: a knob of a kind would
  // silently not be what the benchmark walks on.
  const std::pair<bool, const char*> given[] = {{knobs.height.has_value(), "height"},
                                                {knobs.yaw_deg.has_value(), "yaw_deg"},
                                                {!knobs.size_m.is_none(), "size_m"},
                                                {knobs.resolution.has_value(), "resolution"},
                                                {!knobs.origin.is_none(), "origin"},
                                                {!knobs.centre.is_none(), "centre"},
                                                {knobs.feature_size.has_value(), "feature_size"}};
  for (const auto& [set, name] : given) {
    if (set) {
      throw InputError(std::string(name) +
                       " does not apply to family (a family draws its own parameters from seed); "
                       "use kind for a terrain of your own shape");
    }
  }
  FamilyScene scene = generateFamilyScene(parseTerrainFamily(family), seed);
  return Map{std::move(scene.heights), std::nullopt, std::nullopt};
}

Map terrain(const std::optional<std::string>& kind, const std::optional<std::string>& family,
            std::uint64_t seed, const Knobs& knobs) {
  if (kind.has_value() == family.has_value()) {
    throw InputError(kind ? "kind and family exclude each other: give one of them"
                          : "give kind=KIND or family=NAME");
  }
  if (family) return familyMap(*family, seed, knobs);
  TerrainRequest request;
  request.kind = parseTerrainKind(*kind);
  request.seed = seed;
  if (knobs.resolution) request.resolution = *knobs.resolution;
  if (!knobs.origin.is_none()) request.origin = toVector2(knobs.origin, "origin");
  if (!knobs.size_m.is_none()) request.size = toVector2(knobs.size_m, "size_m");
  request.height = knobs.height;
  if (knobs.yaw_deg) request.yaw = *knobs.yaw_deg * std::numbers::pi / 180.0;
  if (!knobs.centre.is_none()) request.centre = toVector2(knobs.centre, "centre");
  request.feature_size = knobs.feature_size;
  return Map{generateTerrain(request), std::nullopt, std::nullopt};
}

std::vector<std::string> kindNames() {
  std::vector<std::string> names;
  for (const TerrainKind kind : kAllTerrainKinds)
    names.emplace_back(toString(kind));
  return names;
}

std::vector<std::string> familyNames() {
  std::vector<std::string> names;
  for (const TerrainFamily family : kAllTerrainFamilies)
    names.emplace_back(toString(family));
  return names;
}

}  // namespace

void bindTerrain(py::module_& m) {
  m.def(
      "terrain",
      [](const std::optional<std::string>& kind, const std::optional<std::string>& family,
         std::uint64_t seed, const py::object& size_m, std::optional<double> resolution,
         const py::object& origin, std::optional<double> height, std::optional<double> yaw_deg,
         const py::object& centre, std::optional<double> feature_size) {
        return terrain(kind, family, seed,
                       Knobs{height, yaw_deg, size_m, resolution, origin, centre, feature_size});
      },
      py::arg("kind") = py::none(), py::kw_only(), py::arg("family") = py::none(),
      py::arg("seed") = 1, py::arg("size_m") = py::none(), py::arg("resolution") = py::none(),
      py::arg("origin") = py::none(), py::arg("height") = py::none(),
      py::arg("yaw_deg") = py::none(), py::arg("centre") = py::none(),
      py::arg("feature_size") = py::none(),
      ("Generates a terrain height map, as `foothold terrain` does.\n\n"
       "kind: " +
       terrainKindNames() + "; or family: " + terrainFamilyNames() +
       " (the scene of a terrain family, whose parameters are drawn from seed; it takes none of "
       "the kind's knobs). seed: of rough, rocky and every family (default 1). size_m: (W, H) "
       "[m] (default: flat and rough 2 x 2, other primitives 0.5 x 0.5, rocky 1.5 x 1.5, "
       "stairs 2 x 1). resolution: cell side [m] (0.005). origin: centre (x, y) of cell (0, 0) "
       "[m] ((0, 0)); the cell centres span W x H from there. height: primitive height or hole "
       "depth in [0, 0.04] (0.02), rough peak-to-peak amplitude (0.03), stairs rise (0.03); not "
       "for rocky. yaw_deg: rotation of a primitive or of the stairs, counter-clockwise from +x. "
       "centre: (x, y) of a primitive or of the stairs (default: the grid centre). "
       "feature_size: slope run (0.08), step edge offset (0.01), hole radius (0.02), hill "
       "radius (0.04), ridge width (0.06), rough bump size (0.08), stairs tread (0.10) [m].")
          .c_str());
  m.def("terrain_kinds", &kindNames, "The names terrain(kind=...) accepts.");
  m.def("terrain_families", &familyNames, "The names terrain(family=...) and scene() accept.");

  py::class_<FamilyScene>(m, "Scene",
                          "A walking scene of a terrain family: the map, the start pose and the "
                          "path, and the parameters its seed drew.")
      .def_property_readonly("family",
                             [](const FamilyScene& s) { return std::string(toString(s.family)); })
      .def_readonly("seed", &FamilyScene::seed)
      .def_property_readonly(
          "map",
          [](const FamilyScene& s) {
            return Map{s.heights, std::nullopt, std::nullopt};
          },
          "The height map (a copy).")
      .def_property_readonly(
          "start",
          [](const FamilyScene& s) {
            return py::make_tuple(s.start.x(), s.start.y(), s.start.z() * 180.0 / std::numbers::pi);
          },
          "Start pose (x [m], y [m], yaw [deg]) of the trunk centre.")
      .def_readonly("path", &FamilyScene::path, "The path to walk, in walk-path syntax.")
      .def_property_readonly(
          "parameters",
          [](const FamilyScene& s) {
            py::dict d;
            for (const FamilyParameter& p : s.parameters)
              d[py::str(p.name)] = p.value;
            return d;
          },
          "The drawn parameters, by name, in the family's fixed order.");
  m.def(
      "scene",
      [](const std::string& family, std::uint64_t seed) {
        return generateFamilyScene(parseTerrainFamily(family), seed);
      },
      py::arg("family"), py::arg("seed") = 1,
      "The walking scene of a terrain family for a seed (deterministic).");
}

}  // namespace foothold::python
