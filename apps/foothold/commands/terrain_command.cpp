// `foothold terrain`: generate a terrain height map and write it as CSV or PNG
// (with its YAML sidecar). The options map one to one onto TerrainRequest.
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

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "foothold/terrain/terrain_kind.hpp"

namespace foothold::cli {
namespace {

struct TerrainOptions {
  std::string kind;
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
  CLI::Option* height_option = nullptr;
  CLI::Option* yaw_option = nullptr;
  CLI::Option* size_option = nullptr;
  CLI::Option* centre_option = nullptr;
  CLI::Option* feature_size_option = nullptr;
};

void requireMapExtension(const std::string& out) {
  std::string ext = std::filesystem::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".csv" && ext != ".png") {
    throw InputError("--out: '" + out + "' must end in .csv or .png");
  }
}

void runTerrain(const TerrainOptions& o) {
  requireMapExtension(o.out);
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

  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  for (double z : grid.values()) {
    low = std::min(low, z);
    high = std::max(high, z);
  }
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
      "the cell centres span W x H metres from there. See docs/terrain.md.");
  sub->add_option("--kind", options->kind, "Terrain kind: " + terrainKindNames())->required();
  options->height_option = sub->add_option(
      "--height", options->height,
      "Feature height [m]: primitive height or hole depth, in [0, 0.04] (default 0.02); rough "
      "peak-to-peak amplitude (default 0.03); stairs step rise (default 0.03). Not for rocky.");
  options->yaw_option =
      sub->add_option("--yaw-deg", options->yaw_deg,
                      "Rotation of a primitive or of the stairs' ascent about the centre [deg], "
                      "counter-clockwise from +x (default 0).");
  sub->add_option("--seed", options->seed,
                  "Random seed of rough and rocky terrains; the same seed gives the same map "
                  "(default 1).");
  options->size_option = sub->add_option(
      "--size-m", options->size_m,
      "Terrain size W,H [m] (default: flat and rough 2,2; other primitives 0.5,0.5; rocky "
      "1.5,1.5; stairs 2,1).");
  sub->add_option("--resolution", options->resolution, "Cell side [m] (default 0.005).");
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
