// The terrain-family benchmark: `foothold gauntlet` (docs/gauntlet.md).
//
// Walks every planner over seeded scenes of every terrain family
// (terrain_family.hpp): walk i of a family is the scene of seed
// deriveSeed(seed, kGauntletTerrain, i) with the walk seed
// deriveSeed(seed, kGauntletRun, i), the same for every planner, so the
// planners are compared on the same ground with the same noise. Each walk
// runs in a worker thread of its own and is stored by its index: the result
// does not depend on the number of jobs. A walk that cannot start (no
// standing pose in the start area) counts as a start failure, one that
// diverges as diverged; a fall is counted by its cause (fall_cause.hpp).
//
// runGauntlet computes; writeGauntlet writes DIR/gauntlet.csv (one row per
// family and planner), DIR/walks.csv (one row per walk) and
// DIR/gauntlet.json; runGauntletReport adds a picture of one terrain of
// each family, DIR/gauntlet.png and DIR/report.md.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/control/gait_params.hpp"
#include "foothold/experiments/plot_tool.hpp"
#include "foothold/harness/fall_cause.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/robot/hexapod_model.hpp"
#include "foothold/sim/simulation_params.hpp"
#include "foothold/terrain/terrain_family.hpp"

namespace foothold {

/// One planner of the benchmark, under the name its rows carry.
struct GauntletPlanner {
  std::string name;
  PlannerSpec spec;
};

/// The benchmark's plan.
struct GauntletOptions {
  std::vector<TerrainFamily> families{kAllTerrainFamilies.begin(), kAllTerrainFamilies.end()};
  std::vector<GauntletPlanner> planners;  ///< at least one
  int walks = 10;                         ///< walks per family and planner, ≥ 1
  std::uint64_t seed = 1;
  int jobs = 0;  ///< worker threads; 0 = one per core
  HexapodModel model;
  GaitParams gait;
  SimulationParams sim;
  MapSource map_source = MapSource::kTruth;
  /// Called after each walk with (done, total), from a worker thread under a lock.
  std::function<void(std::size_t, std::size_t)> progress;
  /// Asked before each walk starts: true = start no further walk (the result
  /// is then incomplete and runGauntlet throws InputError).
  std::function<bool()> stop_requested;
  /// Where every finished walk is journaled as it ends (empty: nowhere), so
  /// that a stopped or killed benchmark can continue (docs/gauntlet.md,
  /// "Stopping and resuming"). An existing journal is an error unless
  /// `resume`.
  std::filesystem::path journal;
  /// Keep the walks of an existing `journal` (which must belong to this
  /// plan) and run only the others; without a journal file, start afresh.
  bool resume = false;
  /// What the walks depend on besides the plan's fields (the CLI puts the
  /// robot, gait, simulation and learned-planner files here): part of the
  /// journal's identity, so that a journal of other settings is refused.
  std::string journal_context;

  /// Throws InputError naming the field when the plan is empty or out of range.
  void validate() const;
};

/// The plan of `foothold gauntlet --quick` (3 walks) or the full plan (10).
[[nodiscard]] int gauntletWalks(bool quick) noexcept;

/// One walk.
struct GauntletWalk {
  TerrainFamily family = TerrainFamily::kRough;
  std::string planner;
  int index = 0;  ///< i of the family's scenes
  std::uint64_t scene_seed = 0, walk_seed = 0;
  bool start_failed = false;
  bool diverged = false;
  std::string error;  ///< the start-pose or divergence message
  bool completed = false;
  bool fell = false;
  FallCause fall_cause;
  double mean_slip = std::numeric_limits<double>::quiet_NaN();
  int slip_samples = 0;
  double heading_error = 0.0;  ///< [rad]
  double distance = 0.0;       ///< [m]
  int steps_not_achievable = 0;
  double sim_time = 0.0, wall_time = 0.0;  ///< [s]
};

/// One family × planner cell of the table.
struct GauntletCell {
  TerrainFamily family = TerrainFamily::kRough;
  std::string planner;
  int runs = 0;
  int falls = 0;
  std::array<int, kFallCauses.size()> falls_by_cause{};  ///< kFallCauses order
  int start_failures = 0;
  int diverged = 0;
  /// Mean and sample standard deviation over the walks of their mean slip
  /// per stance (walks that fell count with the stances before the fall).
  double mean_slip = std::numeric_limits<double>::quiet_NaN();
  double std_slip = std::numeric_limits<double>::quiet_NaN();
  /// Mean |heading error| over the walks that ended without a fall [deg].
  double mean_abs_heading_error_deg = std::numeric_limits<double>::quiet_NaN();
  int steps_not_achievable = 0;  ///< summed over the walks
};

/// Everything the benchmark measured.
struct GauntletResult {
  std::vector<TerrainFamily> families;
  std::vector<std::string> planners;
  int walks = 0;
  std::uint64_t seed = 0;
  MapSource map_source = MapSource::kTruth;
  std::vector<GauntletWalk> runs;   ///< family-major, then planner, then index
  std::vector<GauntletCell> cells;  ///< family-major, then planner
  double wall_time = 0.0;           ///< [s]
  [[nodiscard]] const GauntletCell* find(TerrainFamily family,
                                         std::string_view planner) const noexcept;
};

/// Runs the benchmark (see the header comment). InputError for a bad plan or
/// when stopped before the end.
[[nodiscard]] GauntletResult runGauntlet(const GauntletOptions& options);

/// Aggregates walks into the cell of (family, planner).
[[nodiscard]] GauntletCell summariseGauntletCell(TerrainFamily family, const std::string& planner,
                                                 const std::vector<GauntletWalk>& walks);

/// What the walks of one planner on one family cost, for choosing among
/// planners by walking: a walk costs its mean slip per stance, or
/// `failure_cost` when it fell, failed to start, diverged or measured no slip.
struct GauntletWalkCost {
  int walks = 0;
  int failures = 0;                                             ///< walks that cost failure_cost
  double mean_cost = std::numeric_limits<double>::quiet_NaN();  ///< NaN without walks
};
[[nodiscard]] GauntletWalkCost gauntletWalkCost(const std::vector<GauntletWalk>& walks,
                                                TerrainFamily family, std::string_view planner,
                                                double failure_cost);

/// Writes DIR/gauntlet.csv, DIR/walks.csv and DIR/gauntlet.json atomically;
/// `dir` must exist.
void writeGauntlet(const GauntletResult& result, const std::filesystem::path& dir);

/// The figures and the report of a result already written to `dir`: the
/// terrain of scene 0 of each family as DIR/terrains/<family>.csv and
/// DIR/terrain-<family>.png, DIR/gauntlet.png and DIR/report.md (with the
/// pictures that could be drawn). Returns the figures that could not be
/// drawn, in words (none without `plots`: then the report has tables only).
std::vector<std::string> writeGauntletReport(const GauntletResult& result,
                                             const std::filesystem::path& dir,
                                             const std::optional<PlotTool>& plots);

/// A learned planner for a benchmark run without a surface of its own: the
/// primitive data of the quick collection protocol (collected into
/// DIR/samples-primitives.csv, or reused when complete there) and the
/// paper's primitives-K1K2K3 surface, saved as DIR/primitives-K1K2K3.json.
/// InputError when the fit fails or the collection is stopped (resumable).
[[nodiscard]] std::shared_ptr<const DecisionSurface> learnBenchmarkSurface(
    const std::filesystem::path& dir, std::uint64_t seed, int jobs, std::ostream* progress,
    const std::atomic<bool>* stop);

/// The benchmark's table as Markdown (report.md and reproduce's report).
[[nodiscard]] std::string gauntletTableMarkdown(const GauntletResult& result);

}  // namespace foothold
