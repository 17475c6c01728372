// The rocky-terrain scenario of the paper's Figs. 8–10 (Belter et al. 2010, §VI).
//
// On the rocky mock-up (terrain/rocky_terrain.hpp: boulders over 13 cm
// beside a corridor whose stones reach 6.5 cm) the robot walks the paper's
// path — 0.5 m forward, 0.06 m left, turn 45° left, 0.1 m forward — twice
// from the same start with the same walk seed: once with nominal footholds
// (no selection) and once with a learned decision surface. Measured per
// run: whether it fell, the final heading against the commanded 45°, the
// largest orientation error √(roll² + pitch²), the highest obstacle a foot
// stood on; the trajectories feed Figs. 8 (trunk and foot heights), 9 (the
// trunk's path in the plane) and 10 (the orientation error over time).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "foothold/experiments/plot_tool.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/terrain/rocky_terrain.hpp"

namespace foothold {

/// The scenario's parameters.
struct RockyScenarioParams {
  /// Seed of the rocky map (the map of `foothold terrain --kind rocky --seed`).
  std::uint64_t terrain_seed = 1;
  /// Base seed of the walks: both use deriveSeed(seed, kScenarioRun, 0).
  std::uint64_t seed = 1;
  /// The path (walk_path.hpp syntax); default the paper's.
  std::string path = "forward 0.5; left 0.06; turn 45; forward 0.1";
  MapSource map_source = MapSource::kTruth;  ///< what both planners read
  LearnedPlannerParams selector;             ///< the learned run's selector
  /// Record both walks for the viewer (recording.bin.gz beside their CSVs).
  bool record_scene = false;
  /// When raised (a signal), both walks end within their physics step and
  /// runRockyScenario throws InputError: an interrupted scenario has no
  /// result. Not owned; nullptr = never.
  const std::atomic<bool>* stop = nullptr;
};

/// One of the two runs.
struct RockyRun {
  WalkSetup setup;
  WalkResult result;
  /// Highest terrain point a foot was put on (searched footholds with
  /// ground contact), above the rocks' base z = 0 [m]; 0 without any.
  double highest_foothold = 0.0;
};

/// Both runs and the map.
struct RockyScenarioResult {
  RockyScenarioParams params;
  RockyTerrain terrain;
  RockyRun nominal;
  RockyRun learned;
  std::string surface_name;  ///< label of the learned surface (e.g. its file name)
};

/// A learned surface and its label.
struct ScenarioSurface {
  std::shared_ptr<const DecisionSurface> surface;
  std::string name;
};

/// The surface the scenario walks with when none is given: the paper's best
/// variant, primitives-K1K2K3, learned from the quick primitive sweep (seed
/// `seed`) collected into DIR/samples-primitives.csv (reused when complete,
/// resumed from its journal when interrupted) and saved as
/// DIR/surfaces/primitives-K1K2K3.json. InputError when the collection is
/// interrupted through `stop` or the fit fails.
[[nodiscard]] ScenarioSurface learnScenarioSurface(const std::filesystem::path& dir,
                                                   std::uint64_t seed, int jobs,
                                                   std::ostream* progress,
                                                   const std::atomic<bool>* stop);

/// The scenario before its walks: the parameters, the rocky map and both
/// runs' setups, with empty results. InputError for a bad path or a missing
/// surface.
[[nodiscard]] RockyScenarioResult prepareRockyScenario(
    const RockyScenarioParams& params, std::shared_ptr<const DecisionSurface> surface,
    const std::string& surface_name);

/// Runs both walks (in parallel when jobs != 1). InputError for a bad path or
/// a missing surface; SimulationError when a simulation diverges.
[[nodiscard]] RockyScenarioResult runRockyScenario(const RockyScenarioParams& params,
                                                   std::shared_ptr<const DecisionSurface> surface,
                                                   const std::string& surface_name, int jobs = 0);

/// Writes DIR/nominal/ and DIR/learned/ (the `walk` files), DIR/terrain.csv
/// (+ .yaml), DIR/path.csv (the commanded waypoints x,y) and DIR/rocky.json
/// (the numbers of both runs). `dir` is created.
void writeRockyScenario(const RockyScenarioResult& result, const std::filesystem::path& dir);

/// Draws Figs. 8, 9 and 10 of the runs written in `dir` into
/// figures/fig8.png, fig9.png, fig10.png; returns the problems (empty = all drawn).
[[nodiscard]] std::vector<std::string> plotRockyScenario(const PlotTool& tool,
                                                         const std::filesystem::path& dir,
                                                         const std::filesystem::path& figures);

}  // namespace foothold
