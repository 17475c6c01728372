// `foothold scan`: carry the simulated structured-light sensor along a
// straight path over a terrain file, build the elevation map frame by frame,
// and write the map, its certainty grid and a JSON summary of its errors
// against the terrain. The work is runStraightScan (mapping module); this
// file parses options and writes files.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/certainty_grid.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/mapping/mapping_config.hpp"
#include "foothold/mapping/scan_summary.hpp"
#include "foothold/mapping/straight_scan.hpp"

namespace foothold::cli {
namespace {

struct ScanOptions {
  std::string terrain;
  double resolution = 0.0;
  std::string origin;
  std::string start;
  std::string end;
  double trunk_height = 0.06;
  double speed = 0.05;
  std::uint64_t seed = 1;
  std::string sensor_config;
  std::string map_config;
  std::string filter = "cas";
  double artifact_tolerance = 0.01;
  std::string out;
  CLI::Option* resolution_option = nullptr;
  CLI::Option* origin_option = nullptr;
  CLI::Option* start_option = nullptr;
  CLI::Option* end_option = nullptr;
  CLI::Option* filter_option = nullptr;
};

// NAME.csv → NAME<suffix>.csv, keeping the map's extension.
std::filesystem::path withSuffix(const std::filesystem::path& path, const std::string& suffix,
                                 const std::string& extension) {
  std::filesystem::path result = path;
  result.replace_filename(path.stem().string() + suffix + extension);
  return result;
}

void runScan(const ScanOptions& o) {
  const std::filesystem::path out(o.out);
  const std::string extension = out.extension().string();
  std::string lower = extension;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower != ".csv" && lower != ".png") {
    throw InputError("--out: '" + o.out + "' must end in .csv or .png");
  }

  MapLoadOptions load;
  if (o.resolution_option->count() > 0) load.resolution = o.resolution;
  if (o.origin_option->count() > 0) load.origin = parseVector2(o.origin, "--origin");
  const HeightGrid terrain = loadHeightGrid(o.terrain, load);

  const StructuredLightSensorParams sensor_params =
      o.sensor_config.empty() ? StructuredLightSensorParams{} : loadSensorParams(o.sensor_config);
  const StructuredLightSensor sensor(sensor_params);

  ElevationMapParams map_params;
  map_params.sensor_noise = sensor_params.noise;  // the gate must know the sensor's noise
  map_params.resolution = terrain.resolution();
  if (!o.map_config.empty()) map_params = loadElevationMapParams(o.map_config, map_params);
  if (o.filter_option->count() > 0 || o.map_config.empty()) {
    map_params.filter = parseMapFilter(o.filter);
  }

  StraightScanOptions scan = defaultStraightScan(terrain.geometry());
  if (o.start_option->count() > 0) scan.start = parseVector2(o.start, "--start");
  if (o.end_option->count() > 0) scan.end = parseVector2(o.end, "--end");
  scan.trunk_height = o.trunk_height;
  scan.speed = o.speed;
  scan.seed = o.seed;
  scan.artifact_tolerance = o.artifact_tolerance;

  const StraightScanResult result = runStraightScan(terrain, sensor, map_params, scan);
  const StraightScanSummary& s = result.summary;

  const Grid<double> certainty = certaintyAsValues(result.map.certainty);
  const std::filesystem::path certainty_path = withSuffix(out, ".certainty", extension);
  const std::filesystem::path summary_path = withSuffix(out, "", ".json");
  saveHeightGrid(result.map.height, out);
  saveHeightGrid(certainty, certainty_path);

  writeStraightScanSummary(summary_path, {o.terrain, o.sensor_config, o.map_config}, sensor_params,
                           map_params, scan, s);

  // A scan that saw nothing has no fraction and no error to print (NaN).
  const std::string known = s.swept_cells == 0
                                ? "no cell swept"
                                : fmt::format("known {:.1f} % of {} swept cells",
                                              100.0 * s.known_fraction, s.swept_cells);
  const std::string error =
      s.errors.compared_cells == 0
          ? "no known cell to compare with the terrain"
          : fmt::format("error over {} known cells: rms {:.2f} mm, p95 {:.2f} mm, max {:.2f} mm",
                        s.errors.compared_cells, 1000.0 * s.errors.rms_error,
                        1000.0 * s.errors.p95_error, 1000.0 * s.errors.max_error);
  std::cout << fmt::format(
      "scan ({} filter, seed {}): {} frames, {} points, {} occluded; {}; {}; artifacts: {} points "
      "injected, {} of {} artifact cells survive; {} holes filled -> {}, {}, {}\n",
      mapFilterName(map_params.filter), o.seed, s.frames, s.points, s.occluded, known, error,
      s.artifacts_injected, s.artifacts_surviving, s.artifact_cells, s.holes_filled, out.string(),
      certainty_path.string(), summary_path.string());
  if (s.points == 0) {
    std::cerr << "scan: warning: the sensor measured no point: the terrain is outside its range "
                 "along this path (see --start, --end and --trunk-height)\n";
  }
}

}  // namespace

void addScanCommand(CLI::App& app) {
  auto options = std::make_shared<ScanOptions>();
  CLI::App* sub = app.add_subcommand(
      "scan",
      "Carry the simulated structured-light sensor in a straight line over a terrain, build the "
      "elevation map (CAS filter or plain mean) and write it on the terrain's grid (NaN where "
      "never observed), its certainty grid as NAME.certainty.csv and a JSON summary NAME.json of "
      "its errors against the terrain. See docs/mapping.md.");
  sub->add_option("--terrain", options->terrain, "True terrain height map (.csv or .png).")
      ->required();
  options->resolution_option = sub->add_option(
      "--resolution", options->resolution,
      "Cell side of the terrain file [m] (default: its sidecar, else 0.005); the map uses it.");
  options->origin_option = sub->add_option(
      "--origin", options->origin,
      "Centre x,y of the terrain's cell (0,0) [m] (default: its sidecar, else 0,0).");
  options->start_option = sub->add_option(
      "--start", options->start,
      "Trunk path start x,y [m] (default: on the terrain's centre row, 5 cm inside the -x end).");
  options->end_option = sub->add_option(
      "--end", options->end,
      "Trunk path end x,y [m] (default: on the centre row, 5 cm inside the +x end).");
  sub->add_option("--trunk-height", options->trunk_height,
                  "Height of the trunk frame origin (the sensor mount's reference) above the "
                  "terrain's median height [m] (default 0.06: Ragno's 4 cm clearance + half "
                  "its thickness).");
  sub->add_option("--speed", options->speed, "Walking speed [m/s] (default 0.05).");
  sub->add_option("--seed", options->seed,
                  "Seed of the sensor noise and artifacts; the same seed gives the same map "
                  "(default 1).");
  sub->add_option("--sensor", options->sensor_config,
                  "Sensor parameters, YAML (default: built-in, as configs/sensor.yaml).");
  sub->add_option("--map-config", options->map_config,
                  "Elevation-map / CAS parameters, YAML (default: built-in, as "
                  "configs/elevation_map.yaml).");
  options->filter_option =
      sub->add_option("--filter", options->filter,
                      "Map filter: cas (certainty gate + spatial pass) or none (plain mean per "
                      "cell); overrides the map config (default cas).")
          ->check(CLI::IsMember({"none", "cas"}));
  sub->add_option("--artifact-tolerance", options->artifact_tolerance,
                  "Height error [m] above which a cell hit by an injected artifact counts as "
                  "corrupted, and as surviving at the end (default 0.01).");
  sub->add_option("--out", options->out,
                  "Output map, .csv or .png (sidecar NAME.yaml, NAME.certainty.*, NAME.json "
                  "beside it).")
      ->required();
  sub->callback([options] { runScan(*options); });
}

}  // namespace foothold::cli
