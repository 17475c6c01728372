// `foothold terrain`: generate a terrain height map and write it as CSV or PNG
// (with its YAML sidecar). With --kind the options map one to one onto
// TerrainRequest; with --family the scene of a terrain family
// (terrain_family.hpp) is written, which draws its own parameters from the
// seed and so takes none of the kind's knobs.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/terrain/terrain_family.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "foothold/terrain/terrain_kind.hpp"

namespace foothold::cli {
namespace {

struct TerrainOptions {
  std::string kind;
  std::string family;
  double height = 0.0;
  double yaw_deg = 0.0;
  std::uint64_t seed = 1;
  std::string size_m;
  double resolution = kDefaultTerrainResolution;
  std::string origin = "0,0";
  std::string centre;
  double feature_size = 0.0;
  std::string out;
  // Which optional knobs the user gave (their absence means "kind default").
  CLI::Option* kind_option = nullptr;
  CLI::Option* family_option = nullptr;
  CLI::Option* height_option = nullptr;
  CLI::Option* yaw_option = nullptr;
  CLI::Option* size_option = nullptr;
  CLI::Option* centre_option = nullptr;
  CLI::Option* feature_size_option = nullptr;
  CLI::Option* resolution_option = nullptr;
  CLI::Option* origin_option = nullptr;
};

void requireMapExtension(const std::string& out) {
  std::string ext = std::filesystem::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".csv" && ext != ".png") {
    throw InputError("--out: '" + out + "' must end in .csv or .png");
  }
}

struct HeightRange {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
};

HeightRange heightRange(const HeightGrid& grid) {
  HeightRange range;
  for (double z : grid.values()) {
    range.low = std::min(range.low, z);
    range.high = std::max(range.high, z);
  }
  return range;
}

void runFamily(const TerrainOptions& o) {
  // A family's scene is fixed by its name and seed: a knob of --kind would
  // silently not be what the benchmark walks on.
  const std::pair<const CLI::Option*, const char*> kind_knobs[] = {
      {o.height_option, "--height"},
      {o.yaw_option, "--yaw-deg"},
      {o.size_option, "--size-m"},
      {o.resolution_option, "--resolution"},
      {o.origin_option, "--origin"},
      {o.centre_option, "--centre"},
      {o.feature_size_option, "--feature-size"}};
  for (const auto& [option, name] : kind_knobs) {
    if (option->count() > 0) {
      throw InputError(std::string(name) +
                       " does not apply to --family (a family draws its own parameters from "
                       "--seed); use --kind for a terrain of your own shape");
    }
  }
  const TerrainFamily family = parseTerrainFamily(o.family);
  const FamilyScene scene = generateFamilyScene(family, o.seed);
  saveHeightGrid(scene.heights, o.out);

  const HeightRange range = heightRange(scene.heights);
  const GridGeometry& g = scene.heights.geometry();
  std::string parameters;
  for (const FamilyParameter& p : scene.parameters) {
    parameters += fmt::format("{}{}={:.6g}", parameters.empty() ? "" : ", ", p.name, p.value);
    // The mixed family's bands record their family by index: name it too.
    if (p.name.ends_with(".family") && p.value >= 0.0 &&
        p.value < static_cast<double>(kAllTerrainFamilies.size())) {
      parameters +=
          fmt::format(" ({})", toString(kAllTerrainFamilies[static_cast<std::size_t>(p.value)]));
    }
  }
  std::cout << fmt::format(
      "terrain family {} (seed {}): {} x {} cells (rows x cols), resolution {} m, "
      "height min {:.4f} m, max {:.4f} m, start x {:.3f} m, y {:.3f} m, yaw {:.1f} deg, "
      "path \"{}\", parameters: {} -> {}\n",
      toString(family), o.seed, g.rows, g.cols, g.resolution, range.low, range.high,
      scene.start.x(), scene.start.y(), scene.start.z() * 180.0 / std::numbers::pi, scene.path,
      parameters, o.out);
}

void runTerrain(const TerrainOptions& o) {
  const bool by_kind = o.kind_option->count() > 0;
  const bool by_family = o.family_option->count() > 0;
  if (by_kind == by_family) {
    throw InputError(by_kind ? "--kind and --family exclude each other: give one of them"
                             : "give --kind KIND or --family NAME");
  }
  requireMapExtension(o.out);
  if (by_family) {
    runFamily(o);
    return;
  }
  TerrainRequest request;
  request.kind = parseTerrainKind(o.kind);
  request.seed = o.seed;
  request.resolution = o.resolution;
  request.origin = parseVector2(o.origin, "--origin");
  if (o.size_option->count() > 0) request.size = parseVector2(o.size_m, "--size-m");
  if (o.height_option->count() > 0) request.height = o.height;
  if (o.yaw_option->count() > 0) request.yaw = o.yaw_deg * std::numbers::pi / 180.0;
  if (o.centre_option->count() > 0) request.centre = parseVector2(o.centre, "--centre");
  if (o.feature_size_option->count() > 0) request.feature_size = o.feature_size;

  const HeightGrid grid = generateTerrain(request);
  saveHeightGrid(grid, o.out);

  const auto [low, high] = heightRange(grid);
  const GridGeometry& g = grid.geometry();
  const Eigen::Vector2d far = g.origin + g.resolution * Eigen::Vector2d(g.cols - 1, g.rows - 1);
  std::cout << fmt::format(
      "terrain {} (seed {}): {} x {} cells (rows x cols), resolution {} m, "
      "x [{:.4g}, {:.4g}] m, y [{:.4g}, {:.4g}] m, height min {:.4f} m, max {:.4f} m -> {}\n",
      toString(request.kind), request.seed, g.rows, g.cols, g.resolution, g.origin.x(), far.x(),
      g.origin.y(), far.y(), low, high, o.out);
}

}  // namespace

void addTerrainCommand(CLI::App& app) {
  auto options = std::make_shared<TerrainOptions>();
  CLI::App* sub = app.add_subcommand(
      "terrain",
      "Generate a terrain height map (flat, a ground primitive, rough, rocky or stairs) and "
      "write it as CSV or 16-bit PNG with a YAML sidecar. Cell (0,0) is centred on --origin and "
      "the cell centres span W x H metres from there. Or write the scene of a terrain family "
      "(--family) and print its start pose, path and drawn parameters. See docs/terrain.md.");
  options->kind_option =
      sub->add_option("--kind", options->kind,
                      "Terrain kind: " + terrainKindNames() + ". Exactly one of --kind, --family.");
  options->family_option = sub->add_option(
      "--family", options->family,
      "Terrain family of the benchmark: " + terrainFamilyNames() +
          ". Its parameters and terrain are drawn from --seed; the layout is fixed (1.4 x 1.0 m "
          "at 0.005 m, rocky 1.5 x 1.5 m), so the kind's knobs (--height, --yaw-deg, --size-m, "
          "--resolution, --origin, --centre, --feature-size) are refused.");
  options->height_option = sub->add_option(
      "--height", options->height,
      "Feature height [m]: primitive height or hole depth, in [0, 0.04] (default 0.02); rough "
      "peak-to-peak amplitude (default 0.03); stairs step rise (default 0.03). Not for rocky.");
  options->yaw_option =
      sub->add_option("--yaw-deg", options->yaw_deg,
                      "Rotation of a primitive or of the stairs' ascent about the centre [deg], "
                      "counter-clockwise from +x (default 0).");
  sub->add_option("--seed", options->seed,
                  "Random seed of rough and rocky terrains and of every family; the same seed "
                  "gives the same map (default 1).");
  options->size_option = sub->add_option(
      "--size-m", options->size_m,
      "Terrain size W,H [m] (default: flat and rough 2,2; other primitives 0.5,0.5; rocky "
      "1.5,1.5; stairs 2,1).");
  options->resolution_option =
      sub->add_option("--resolution", options->resolution, "Cell side [m] (default 0.005).");
  options->origin_option =
      sub->add_option("--origin", options->origin, "Centre x,y of cell (0,0) [m] (default 0,0).");
  options->centre_option =
      sub->add_option("--centre", options->centre,
                      "Centre x,y of a primitive or of the stairs [m] (default: the grid centre).");
  options->feature_size_option = sub->add_option(
      "--feature-size", options->feature_size,
      "Characteristic size [m]: slope run (0.08), step edge offset (0.01), hole radius (0.02), "
      "hill radius (0.04), ridge width (0.06), rough bump size (0.08), stairs tread (0.10).");
  sub->add_option("--out", options->out,
                  "Output file, .csv or .png (a .yaml sidecar is written "
                  "beside it).")
      ->required();
  sub->callback([options] { runTerrain(*options); });
}

}  // namespace foothold::cli
