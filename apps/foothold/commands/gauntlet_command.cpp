// `foothold gauntlet`: the terrain-family benchmark — every planner over
// seeded scenes of every terrain family, with falls by cause, a table, a
// figure and a report (docs/gauntlet.md). The work is foothold::runGauntlet
// (experiments).
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/control/gait_params.hpp"
#include "foothold/core/directories.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"
#include "foothold/experiments/gauntlet.hpp"
#include "foothold/experiments/gauntlet_comparison.hpp"
#include "foothold/harness/progress_line.hpp"
#include "foothold/robot/hexapod_yaml.hpp"
#include "foothold/sim/simulation_yaml.hpp"

namespace foothold::cli {
namespace {

struct GauntletCommandOptions {
  bool quick = false;
  int walks = 0;
  int jobs = 0;
  std::uint64_t seed = 1;
  std::string families;
  std::string planners = "nominal,random,heuristic,learned";
  std::string surface;
  std::string map_source = "truth";
  std::string robot, gait, sim;
  std::string plots;
  std::string out;
  bool resume = false;
  CLI::Option* walks_option = nullptr;
};

// What the walks depend on besides the plan: the configuration files' text
// and the learned planner's file, so that a journal of other settings is
// refused on --resume.
std::string journalContext(const GauntletCommandOptions& o) {
  std::string context;
  const auto add = [&context](const char* name, const std::string& path) {
    context += std::string(name) + "=" + (path.empty() ? "" : readTextFile(path, name)) + ";";
  };
  add("robot", o.robot);
  add("gait", o.gait);
  add("sim", o.sim);
  context += "surface=" + o.surface;
  return context;
}

std::string number(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-";
}

void runGauntletCommand(const GauntletCommandOptions& o) {
  // SIGINT and SIGTERM stop the benchmark between walks (and a collection of
  // the learned surface, resumably).
  const InterruptFlag interrupt;
  GauntletOptions options;
  options.walks = o.walks_option->count() > 0 ? o.walks : gauntletWalks(o.quick);
  options.seed = o.seed;
  options.jobs = o.jobs;
  options.map_source = parseMapSource(o.map_source);
  if (!o.robot.empty()) options.model = loadHexapodModel(o.robot);
  if (!o.gait.empty()) options.gait = loadGaitParams(o.gait);
  if (!o.sim.empty()) options.sim = loadSimulationParams(o.sim);
  if (!o.families.empty()) {
    options.families.clear();
    for (const std::string& name : splitList(o.families, "--families"))
      options.families.push_back(parseTerrainFamily(name));
  }
  const std::filesystem::path out = o.out;
  createDirectories(out, "--out");
  const bool interactive = ::isatty(::fileno(stderr)) != 0;
  for (const std::string& name : splitList(o.planners, "--planners")) {
    GauntletPlanner planner;
    planner.name = name;
    if (name == "learned") {
      planner.spec.kind = PlannerSpec::Kind::kLearned;
      if (!o.surface.empty()) {
        planner.spec = parsePlannerSpec(o.surface);
        if (planner.spec.kind != PlannerSpec::Kind::kLearned) {
          throw InputError("--surface: '" + o.surface +
                           "' is not a decision-surface or slip-model .json file");
        }
      } else if (std::filesystem::exists(defaultLearnedModelPath())) {
        planner.spec = parsePlannerSpec("learned");
        std::cout << "gauntlet: the learned planner uses " << defaultLearnedModelPath().string()
                  << '\n';
      } else {
        std::cout << "gauntlet: learning the learned planner's surface (quick primitive "
                     "collection) into "
                  << (out / "learned").string() << '\n';
        planner.spec.surface = learnBenchmarkSurface(
            out / "learned", o.seed, o.jobs, interactive ? &std::cerr : nullptr, interrupt.flag());
      }
    } else if (name == "nominal" || name == "random" || name == "heuristic") {
      planner.spec = parsePlannerSpec(name);
    } else {
      throw InputError("--planners: '" + name + "' is not nominal, random, heuristic or learned");
    }
    options.planners.push_back(std::move(planner));
  }
  const PlotToolStatus plots =
      findPlotTool(o.plots.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.plots));

  ProgressLine line(interactive ? &std::cerr : nullptr, "gauntlet");
  options.progress = [&line](std::size_t done, std::size_t total) {
    line.update(done, total, 0, "walks");
  };
  options.stop_requested = [&interrupt] { return interrupt.raised(); };
  options.journal = out / "gauntlet.journal";
  options.resume = o.resume;
  options.journal_context = journalContext(o);
  const GauntletResult r = runGauntlet(options);
  line.finish();
  writeGauntlet(r, out);
  const std::vector<std::string> problems = writeGauntletReport(r, out, plots.tool);
  std::filesystem::remove(options.journal);

  std::cout << fmt::format("{:<16}{:<11}{:>5}{:>7}{:>8}{:>11}{:>10}{:>14}{:>16}\n", "family",
                           "planner", "runs", "falls", "starts", "mean_slip", "std_slip",
                           "heading_err", "not_achievable");
  for (const GauntletCell& c : r.cells) {
    std::cout << fmt::format("{:<16}{:<11}{:>5}{:>7}{:>8}{:>11}{:>10}{:>14}{:>16}\n",
                             toString(c.family), c.planner, c.runs, c.falls, c.start_failures,
                             number(c.mean_slip, 4), number(c.std_slip, 4),
                             number(c.mean_abs_heading_error_deg, 1), c.steps_not_achievable);
  }
  const GauntletComparisons comparisons = compareGauntletPlanners(r, kGauntletReferencePlanner);
  for (const GauntletMeanRatio& m : comparisons.means) {
    std::cout << fmt::format(
        "gauntlet: {} against {}: mean slip ratio {} over {} families (95 % interval {}-{})\n",
        m.planner, comparisons.reference, number(m.mean_ratio, 2), m.families, number(m.low, 2),
        number(m.high, 2));
  }
  if (!plots.tool) std::cout << "no figures: " << plots.problem << '\n';
  for (const std::string& p : problems)
    std::cout << "figure problem: " << p << '\n';
  std::cout << fmt::format(
      "gauntlet: {} walks in {} -> {}/gauntlet.csv, walks.csv, gauntlet.json, report.md{}\n",
      r.runs.size(), formatDuration(r.wall_time), o.out,
      plots.tool && problems.empty() ? ", gauntlet.png" : "");
}

}  // namespace

void addGauntletCommand(CLI::App& app) {
  auto options = std::make_shared<GauntletCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "gauntlet",
      "The terrain-family benchmark: walk every planner over seeded scenes of every terrain "
      "family (" +
          terrainFamilyNames() +
          ") and write OUT/gauntlet.csv (falls by cause, slip, heading error, steps not "
          "achievable, start failures per family and planner), walks.csv, gauntlet.json, "
          "gauntlet.png and report.md. See docs/gauntlet.md.");
  sub->add_flag("--quick", options->quick, "3 walks per family and planner (default: 10).");
  options->walks_option = sub->add_option("--walks", options->walks,
                                          "Walks per family and planner (overrides --quick).");
  sub->add_option("--jobs", options->jobs, "Worker threads (default 0: one per core).")
      ->check(atLeast(0));
  sub->add_option("--seed", options->seed, "Base seed of the scenes and walks (default 1).");
  sub->add_option("--families", options->families,
                  "Comma-separated families (default: all of " + terrainFamilyNames() + ").");
  sub->add_option("--planners", options->planners,
                  "Comma-separated planners among nominal, random, heuristic, learned (default: "
                  "all four).");
  sub->add_option("--surface", options->surface,
                  "Decision surface or slip model of the learned planner (default: the shipped "
                  "model, $FOOTHOLD_MODEL or models/learned.json; without one, learn "
                  "primitives-K1K2K3 from the quick primitive collection into OUT/learned).");
  sub->add_option("--map-source", options->map_source,
                  "truth (default) or sensor: what every planner reads.");
  sub->add_option("--robot", options->robot,
                  "Robot YAML file (default: configs/ragno.yaml values).");
  sub->add_option("--gait", options->gait, "Gait YAML file (default: configs/gait.yaml values).");
  sub->add_option("--sim", options->sim,
                  "Simulation YAML file (default: configs/simulation.yaml values).");
  sub->add_option("--plots", options->plots,
                  "The figure script (default: $FOOTHOLD_PLOTS, else scripts/plots of the source "
                  "tree).");
  sub->add_option("--out", options->out, "Output directory (created).")->required();
  sub->add_flag("--resume", options->resume,
                "Continue a stopped or killed benchmark of the same plan and settings from "
                "OUT/gauntlet.journal: the walks it holds are kept, the others run.");
  sub->callback([options] { runGauntletCommand(*options); });
}

}  // namespace foothold::cli
