// `foothold walk`: one simulated walk of the hexapod over a terrain, with a
// foothold planner, writing the trajectory, the stances and a summary
// (docs/walk.md). The run itself is foothold::runWalk (experiments).
#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <thread>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/control/gait_params.hpp"
#include "foothold/core/directories.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/mapping/mapping_config.hpp"
#include "foothold/robot/hexapod_yaml.hpp"
#include "foothold/sim/simulation_yaml.hpp"
#include "foothold/terrain/terrain_family.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "foothold/terrain/terrain_kind.hpp"
#include "foothold/viewer/live_recording.hpp"
#include "foothold/viewer/viewer_app.hpp"

namespace foothold::cli {
namespace {

struct WalkOptions {
  std::string terrain_file;
  std::string kind;
  std::string family;
  std::uint64_t terrain_seed = 1;
  std::uint64_t seed = 0;
  std::string planner = "nominal";
  std::string path = "forward 0.5";
  std::string map_source = "truth";
  double approach_scan = kDefaultApproachScan;
  std::string sensor_config;
  std::string map_config;
  std::string select_at;
  std::string robot;
  std::string gait;
  std::string sim;
  std::string start;
  std::string out;
  bool view = false;
  std::string screenshot;
  int after_frames = 30;
  CLI::Option* seed_option = nullptr;
  CLI::Option* path_option = nullptr;
};

// --view: the walk runs in a worker thread, paced to real time while the
// window is open, and the viewer follows the recording as it grows.
WalkResult runWalkWithViewer(WalkSetup& setup, const ViewerOptions& viewer) {
  LiveRecording live;
  const auto wall_start = std::chrono::steady_clock::now();
  setup.on_recording_frame = [&live, wall_start](const WalkRecording& growing) {
    live.publish(growing);
    if (live.viewer_closed) return;
    const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(growing.frames.back().time));
    std::this_thread::sleep_until(due);
  };
  WalkResult result;
  std::exception_ptr walk_error;
  std::thread walk([&] {
    try {
      result = runWalk(setup);
      live.finish("walk finished: " + std::string(result.completed ? "completed" : "ended"));
    } catch (...) {
      walk_error = std::current_exception();
      live.finish("walk failed");
    }
  });
  try {
    runLiveViewer(live, viewer);
  } catch (const std::exception& e) {
    // No window (no display): the walk still runs and writes its files.
    live.viewer_closed = true;
    std::cerr << "foothold: warning: " << e.what() << "; the walk goes on without the viewer\n";
  }
  walk.join();
  if (walk_error) std::rethrow_exception(walk_error);
  return result;
}

void runWalkCommand(const WalkOptions& o) {
  // From here on SIGINT and SIGTERM end the walk cleanly, with no result files.
  const InterruptFlag interrupt;
  WalkSetup setup;
  if (!o.robot.empty()) setup.model = loadHexapodModel(o.robot);
  if (!o.gait.empty()) setup.gait = loadGaitParams(o.gait);
  if (!o.sim.empty()) setup.sim = loadSimulationParams(o.sim);
  if (!o.select_at.empty()) setup.gait.select_at = parseFootholdTiming(o.select_at);
  setup.path = parseWalkPath(o.path);
  setup.planner = parsePlannerSpec(o.planner);
  setup.map_source = parseMapSource(o.map_source);
  setup.approach_scan = o.approach_scan;
  if (!o.sensor_config.empty() || !o.map_config.empty()) {
    if (setup.map_source != MapSource::kSensor) {
      throw InputError(
          "--sensor and --map-config configure the sensor map: give --map-source sensor");
    }
    if (!o.sensor_config.empty()) setup.sensor = loadSensorParams(o.sensor_config);
    if (!o.map_config.empty()) setup.map = loadElevationMapParams(o.map_config, setup.map);
  }
  if (o.seed_option->count() > 0) setup.seed = o.seed;
  if (!o.start.empty()) {
    const Eigen::Vector3d s = parseVector3(o.start, "--start");
    setup.start = Eigen::Vector3d(s.x(), s.y(), s.z() * std::numbers::pi / 180.0);
  }
  if (!o.terrain_file.empty()) {
    setup.terrain = loadHeightGrid(o.terrain_file);
  } else if (!o.family.empty()) {
    // A scene of the terrain-family benchmark: its start and path unless given.
    FamilyScene scene = generateFamilyScene(parseTerrainFamily(o.family), o.terrain_seed);
    setup.terrain = std::move(scene.heights);
    if (!setup.start) setup.start = scene.start;
    if (o.path_option->count() == 0) setup.path = parseWalkPath(scene.path);
  } else {
    TerrainRequest request;
    request.kind = parseTerrainKind(o.kind);
    request.seed = o.terrain_seed;
    setup.terrain = generateTerrain(request);
  }
  const std::filesystem::path dir(o.out);
  createDirectories(dir, "--out");

  setup.record_scene = true;  // DIR/recording.bin.gz for `foothold view` and `render`
  ViewerOptions viewer;
  viewer.after_frames = o.after_frames;
  if (!o.screenshot.empty()) viewer.screenshot = std::filesystem::path(o.screenshot);
  setup.stop = interrupt.flag();
  const WalkResult r = o.view ? runWalkWithViewer(setup, viewer) : runWalk(setup);
  if (r.stopped) {
    // No result files: a stopped walk is not a result.
    std::cout << fmt::format("walk: stopped by a signal after {:.2f} s; nothing written\n",
                             r.sim_time)
              << std::flush;
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
  writeWalkResults(r, setup, dir);
  const std::string end =
      r.completed ? "completed" : (r.timed_out ? "timed out" : std::string(toString(r.status)));
  const std::string cause =
      r.fell
          ? fmt::format(" ({}{}{}: {})", toString(r.fall_cause.kind),
                        r.fall_cause.leg >= 0 ? ", leg " : "",
                        r.fall_cause.leg >= 0 ? legName(r.fall_cause.leg) : "", r.fall_cause.detail)
          : std::string();
  // A walk too short for a whole stance has no mean slip (NaN): say so.
  const std::string slip = r.slip_samples == 0 ? std::string("no stance's slip measured")
                                               : fmt::format("mean slip {:.4f} over {} stances",
                                                             r.mean_slip, r.slip_samples);
  std::cout << fmt::format(
      "walk ({}, seed {}): {}{} after {:.2f} s; distance {:.3f} m, heading error {:.1f} deg, "
      "max orientation error {:.1f} deg, {}, {} steps not achievable; {:.1f}x real time -> {}\n",
      r.planner, r.seed, end, cause, r.sim_time, r.distance,
      r.heading_error * 180.0 / std::numbers::pi,
      r.max_orientation_error * 180.0 / std::numbers::pi, slip, r.steps_not_achievable,
      r.wall_time > 0.0 ? r.sim_time / r.wall_time : 0.0, o.out);
}

}  // namespace

void addWalkCommand(CLI::App& app) {
  auto options = std::make_shared<WalkOptions>();
  CLI::App* sub = app.add_subcommand(
      "walk",
      "Simulate the hexapod walking a path over a terrain with a foothold planner (ODE). "
      "Writes OUT/trajectory.csv, OUT/stances.csv, OUT/summary.json and the viewer's "
      "OUT/recording.bin.gz. A fall is a result "
      "(exit 0); bad input exits 2, a diverging simulation 3. See docs/walk.md.");
  auto* terrain = sub->add_option("--terrain", options->terrain_file,
                                  "Terrain height map (.csv or .png with its YAML sidecar).");
  auto* kind = sub->add_option("--kind", options->kind,
                               "Generate the terrain instead: " + terrainKindNames());
  auto* family =
      sub->add_option("--family", options->family,
                      "Walk a scene of a terrain family instead (" + terrainFamilyNames() +
                          "), with the scene's start and path unless --start or --path is given; "
                          "--terrain-seed is the scene seed (docs/gauntlet.md).");
  terrain->excludes(kind);
  terrain->excludes(family);
  kind->excludes(terrain);
  kind->excludes(family);
  family->excludes(terrain);
  family->excludes(kind);
  sub->add_option("--terrain-seed", options->terrain_seed,
                  "Seed of a generated rough or rocky terrain or of a family scene (default 1).");
  options->seed_option = sub->add_option(
      "--seed", options->seed,
      "Seed of the run: noise and solver randomness; the same seed repeats a run bit for bit "
      "on one build. Without it the run is non-deterministic and its seed is reported.");
  sub->add_option(
      "--planner", options->planner,
      "nominal, random, heuristic, learned (the shipped model: $FOOTHOLD_MODEL or "
      "models/learned.json), or a decision-surface or slip-model .json file (default nominal).");
  options->path_option =
      sub->add_option("--path", options->path,
                      "Segments separated by ';': forward|back|left|right D [m], turn A [deg, + = "
                      "left] (default \"forward 0.5\").");
  sub->add_option("--map-source", options->map_source,
                  "truth (the terrain itself) or sensor (the structured-light sensor's CAS "
                  "elevation map) (default truth).");
  sub->add_option("--approach-scan", options->approach_scan,
                  "With --map-source sensor: the map starts with what the sensor saw on the last "
                  "D metres of a straight approach to the start (default 0.5; 0 = put down by "
                  "hand, with nothing mapped).");
  sub->add_option("--sensor", options->sensor_config,
                  "With --map-source sensor: sensor parameters, YAML (default: built-in, as "
                  "configs/sensor.yaml).");
  sub->add_option("--map-config", options->map_config,
                  "With --map-source sensor: elevation-map / CAS parameters, YAML, e.g. "
                  "coefficient_smoothing (default: built-in, as configs/elevation_map.yaml).");
  sub->add_option("--select-at", options->select_at,
                  "end-of-swing (the paper's timing, default) or before-swing.");
  sub->add_option("--robot", options->robot,
                  "Robot YAML file (default: the built-in Ragno, = configs/ragno.yaml).");
  sub->add_option("--gait", options->gait, "Gait YAML file (default: configs/gait.yaml values).");
  sub->add_option("--sim", options->sim,
                  "Physics engine YAML file: time step, solver, contacts, fall rules (default: "
                  "configs/simulation.yaml values). docs/simulator.md.");
  sub->add_option("--start", options->start,
                  "Start pose x,y,yaw_deg [m, m, deg] (default: 0.25 m in from the low-x edge, "
                  "centred in y, facing +x).");
  sub->add_option("--out", options->out, "Output directory (created if missing).")->required();
  sub->add_flag("--view", options->view,
                "Show the walk live in the 3-D viewer, paced to real time while the window is "
                "open (closing it lets the walk finish at full speed). docs/viewer.md.");
  sub->add_option("--screenshot", options->screenshot,
                  "With --view: save the window's image (PNG) after --after-frames frames and "
                  "close the window.");
  sub->add_option("--after-frames", options->after_frames,
                  "With --screenshot: frames to draw first (default 30).")
      ->check(atLeast(1));
  sub->callback([options] {
    if (options->terrain_file.empty() && options->kind.empty() && options->family.empty()) {
      throw InputError("walk: give --terrain FILE, --kind KIND or --family NAME");
    }
    if (!options->screenshot.empty() && !options->view) {
      throw InputError("walk: --screenshot needs --view");
    }
    runWalkCommand(*options);
  });
}

}  // namespace foothold::cli
