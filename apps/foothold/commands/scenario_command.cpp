// `foothold scenario rocky`: the rocky-terrain walks of the paper's Figs.
// 8–10, with nominal footholds and with a learned surface, their numbers
// and figures (docs/experiments.md). The work is foothold::runRockyScenario.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/angles.hpp"
#include "foothold/core/directories.hpp"
#include "foothold/core/error.hpp"
#include "foothold/experiments/rocky_scenario.hpp"
#include "foothold/viewer/offscreen_render.hpp"
#include "foothold/viewer/run_directory.hpp"

namespace foothold::cli {
namespace {

struct ScenarioOptions {
  std::string name;
  std::uint64_t seed = 1;
  std::uint64_t terrain_seed = 1;
  std::string surface;
  std::string map_source = "truth";
  std::string path = RockyScenarioParams{}.path;
  int jobs = 0;
  std::string plots;
  std::string out;
  CLI::Option* terrain_seed_option = nullptr;
};

void runScenario(const ScenarioOptions& o) {
  const InterruptFlag interrupt;  // SIGINT/SIGTERM: the collection and walks stop, exit 2
  const std::filesystem::path dir(o.out);
  createDirectories(dir, "--out");
  RockyScenarioParams params;
  params.seed = o.seed;
  params.terrain_seed = o.terrain_seed_option->count() > 0 ? o.terrain_seed : o.seed;
  params.map_source = parseMapSource(o.map_source);
  params.path = o.path;

  std::shared_ptr<const DecisionSurface> surface;
  std::string surface_name;
  if (!o.surface.empty()) {
    surface = std::make_shared<const DecisionSurface>(DecisionSurface::load(o.surface));
    surface_name = std::filesystem::path(o.surface).filename().string();
  } else {
    // No surface given: the paper's best variant from the quick primitive sweep.
    std::cout << "no --surface: learning primitives-K1K2K3 from the quick primitive sweep\n";
    ScenarioSurface learned = learnScenarioSurface(
        dir, o.seed, o.jobs, ::isatty(::fileno(stderr)) != 0 ? &std::cerr : nullptr,
        interrupt.flag());
    surface = std::move(learned.surface);
    surface_name = std::move(learned.name);
  }

  params.record_scene = true;  // for the 3-D pictures below
  params.stop = interrupt.flag();
  const RockyScenarioResult r = runRockyScenario(params, surface, surface_name, o.jobs);
  writeRockyScenario(r, dir);
  const PlotToolStatus plots =
      findPlotTool(o.plots.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.plots));
  std::vector<std::string> problems;
  if (plots.tool) {
    problems = plotRockyScenario(*plots.tool, dir, dir);
  } else {
    problems.push_back(plots.problem);
  }
  for (const char* run : {"nominal", "learned"}) {
    try {
      renderOverview(loadRunDirectory(dir / run).recording,
                     dir / fmt::format("rocky-{}-3d.png", run));
    } catch (const std::exception& e) {
      problems.push_back(fmt::format("3-D image of the {} run: {}", run, e.what()));
    }
  }
  for (const auto& [label, run] :
       {std::pair{"nominal", &r.nominal}, std::pair{"learned", &r.learned}}) {
    const WalkResult& w = run->result;
    std::cout << fmt::format(
        "{:<8} {}; final heading {:.1f} deg (commanded {:.1f}, error {:+.1f}); largest "
        "orientation error {:.1f} deg; highest foothold {:.1f} cm; distance {:.2f} m\n",
        label,
        w.fell ? fmt::format("fell at {:.1f} s", w.fall_time)
               : (w.completed ? std::string("completed") : std::string(toString(w.status))),
        w.final_heading * kDegreesPerRadian, w.commanded_heading * kDegreesPerRadian,
        w.heading_error * kDegreesPerRadian, w.max_orientation_error * kDegreesPerRadian,
        100.0 * run->highest_foothold, w.distance);
  }
  for (const std::string& p : problems)
    std::cout << "figure problem: " << p << '\n';
  std::cout << fmt::format(
      "scenario rocky ({}) -> {}/rocky.json, nominal/, learned/{}\n", surface_name, o.out,
      problems.empty() ? ", fig8.png, fig9.png, fig10.png, rocky-*-3d.png" : "");
}

}  // namespace

void addScenarioCommand(CLI::App& app) {
  auto options = std::make_shared<ScenarioOptions>();
  CLI::App* sub = app.add_subcommand(
      "scenario",
      "The rocky-terrain scenario of the paper's Figs. 8-10: walk 0.5 m forward, 0.06 m left, "
      "turn 45 deg left, 0.1 m forward on the rocky map, once with nominal footholds and once "
      "with a learned surface; write both walks, OUT/rocky.json and Figs. 8, 9, 10. See "
      "docs/experiments.md.");
  sub->add_option("name", options->name, "The scenario: rocky.")
      ->required()
      ->check(CLI::IsMember({"rocky"}));
  sub->add_option("--seed", options->seed,
                  "Seed of the walks, and of the map unless --terrain-seed is given (default 1).");
  options->terrain_seed_option = sub->add_option("--terrain-seed", options->terrain_seed,
                                                 "Seed of the rocky map (default: --seed).");
  sub->add_option("--surface", options->surface,
                  "Decision surface (.json) of the learned run (default: learn primitives-K1K2K3 "
                  "from the quick primitive sweep, collected into OUT).");
  sub->add_option("--map-source", options->map_source, "truth (default) or sensor.");
  sub->add_option("--path", options->path,
                  "The path (as `walk --path`; default the paper's \"forward 0.5; left 0.06; turn "
                  "45; forward 0.1\").");
  sub->add_option("--jobs", options->jobs, "Worker threads (default 0: one per core).")
      ->check(atLeast(0));
  sub->add_option("--plots", options->plots, "The figure script (default: scripts/plots).");
  sub->add_option("--out", options->out, "Output directory (created).")->required();
  sub->callback([options] { runScenario(*options); });
}

}  // namespace foothold::cli
