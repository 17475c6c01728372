// Reproducing the paper in one call: `foothold reproduce`.
//
// reproducePaper runs, into one directory: both data collections, the four
// decision surfaces with Figs. 4 and 5, the Fig. 6 window, the Fig. 7
// comparison (on the true terrain and again on the structured-light sensor's
// map), the rocky scenario of Figs. 8–10 with the best learned surface, and
// the terrain-family benchmark (gauntlet.hpp) with the same surface and the
// shipped descriptor model (`--planner learned`); then it
// writes report.md and report.json, which set each of the paper's
// findings (docs/design.md "The paper's findings") beside foothold's measured
// numbers and a plain verdict (findings.hpp). Nothing in it is tuned towards
// the paper: the protocols are fixed by reproductionPlan, and a finding that
// does not reproduce is reported with its data.
//
// Two sizes: the full plan (finishes within an hour on 2 cores) and the
// quick plan (within ten minutes), which sweeps fewer primitive heights and
// yaws, collects fewer random walks and walks shorter and fewer runs.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "foothold/experiments/fig7_evaluation.hpp"
#include "foothold/experiments/findings.hpp"
#include "foothold/experiments/gauntlet.hpp"
#include "foothold/experiments/rocky_scenario.hpp"
#include "foothold/harness/collection_protocol.hpp"

namespace foothold {

/// The protocols of one reproduction.
struct ReproductionPlan {
  bool quick = false;
  CollectionProtocol random;
  CollectionProtocol primitives;
  LearningParams learning;
  EvaluationProtocol evaluation;
  RockyScenarioParams rocky;
  bool sensor_evaluation = true;  ///< also run Fig. 7 on the sensor's map
  /// Walks per family and planner of the terrain-family benchmark run with
  /// the best surface (gauntlet.hpp; not in the paper); 0 = not run.
  int gauntlet_walks = 10;
  /// Its families (default: all).
  std::vector<TerrainFamily> gauntlet_families{kAllTerrainFamilies.begin(),
                                               kAllTerrainFamilies.end()};
};

/// Full: random 200 walks of 0.5 m, primitives two sweeps of 560 trials,
/// Fig. 7 over 10 runs of 1 m (the paper: 3 runs; more runs make the
/// verdicts meaningful). Quick: random 24 walks of 0.4 m, primitives one sweep
/// over heights 0, 2, 4 cm and yaws 0, 90, 180, 270° (168 trials), Fig. 7
/// over 3 runs of 0.5 m; the terrain-family benchmark 10 walks per family and
/// planner (quick: 3). Every seed is `seed`.
[[nodiscard]] ReproductionPlan reproductionPlan(bool quick, std::uint64_t seed = 1);

/// How to run it.
struct ReproduceOptions {
  std::filesystem::path out;  ///< output directory (created)
  ReproductionPlan plan = reproductionPlan(false);
  int jobs = 0;  ///< worker threads; 0 = one per core
  /// The figure script; unset = findPlotTool's search.
  std::optional<std::filesystem::path> plot_script;
  std::ostream* log = nullptr;       ///< one line per stage (stdout), or nullptr
  std::ostream* progress = nullptr;  ///< progress lines (a terminal), or nullptr
  /// Interrupts the run at its next walk; what was finished is kept in the
  /// stages' journals for `resume`.
  const std::atomic<bool>* stop = nullptr;
  /// Continue a stopped reproduction in `out` stage by stage: finished
  /// collections, Fig. 7 walks, the rocky scenario and benchmark walks are
  /// read from their journals, the rest runs. Without it, a journal that a
  /// stopped run left in `out` is an InputError (complete sample files of the
  /// same protocol are reused either way).
  bool resume = false;
  /// Draws a recorded walk directory into a PNG (the viewer's off-screen
  /// renderer, which lives above this module and is passed in by the CLI).
  /// When set, the rocky walks are recorded and each is rendered into
  /// DIR/rocky-<run>-3d.png for the report (Fig. 9 as a 3-D picture); an
  /// exception becomes a problem of the report.
  std::function<void(const std::filesystem::path& run_dir, const std::filesystem::path& png)>
      render_walk;
};

/// What it found.
struct ReproduceResult {
  std::vector<Finding> findings;
  std::vector<std::string> problems;  ///< figures that could not be drawn, in words
  std::filesystem::path report;       ///< DIR/report.md
  double wall_time = 0.0;             ///< [s]
};

/// Runs everything (see the header comment). InputError on bad options,
/// when interrupted (ReproduceOptions::resume continues it), or on a stopped
/// run's journal without `resume`; SimulationError only if a scenario walk
/// diverges. The journals are removed once the report is written.
[[nodiscard]] ReproduceResult reproducePaper(const ReproduceOptions& options);

/// The journals a reproduction into `out` keeps while it runs, in stage
/// order: both collections, both Fig. 7 evaluations, the rocky scenario and
/// the benchmark (whether or not they exist).
[[nodiscard]] std::vector<std::filesystem::path> reproductionJournals(
    const std::filesystem::path& out);

}  // namespace foothold
