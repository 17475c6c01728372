// `foothold score`: assess every cell of the search window around a nominal
// foothold with a planner (the learned surface or a baseline), write the
// per-cell table and print the chosen cell (docs/selection.md).
#include <fmt/format.h>

#include <array>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/grid/certainty_grid.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/selection/planner_spec.hpp"
#include "foothold/selection/score_table.hpp"

namespace foothold::cli {
namespace {

struct ScoreOptions {
  std::string map;
  double resolution = 0.0;
  std::string origin;
  std::string surface;
  std::string selector;
  std::string nominal;
  std::string foot_dir = "0,0,-1";
  int window = LearnedPlannerParams{}.window;
  double k = LearnedPlannerParams{}.k;
  double q_max = std::numeric_limits<double>::infinity();
  std::string certainty;
  double min_certainty = CertaintyParams{}.min_certainty;
  std::uint64_t seed = 1;
  std::string out;
  CLI::Option* resolution_option = nullptr;
  CLI::Option* origin_option = nullptr;
  CLI::Option* k_option = nullptr;
  CLI::Option* q_max_option = nullptr;
};

// The planner the options name, with the window and certainty gate they set.
PlannerSpec plannerSpec(const ScoreOptions& o) {
  if (!o.surface.empty() && !o.selector.empty() && o.selector != "learned") {
    throw InputError("--surface and --selector " + o.selector +
                     " exclude each other (a surface means the learned selector)");
  }
  const std::string kind = o.surface.empty() ? o.selector : "learned";
  if (kind.empty()) throw InputError("give --surface FILE or --selector nominal|random|heuristic");
  if (kind != "nominal" && kind != "random" && kind != "heuristic" && kind != "learned") {
    throw InputError("--selector: '" + kind +
                     "' is not one of nominal, random, heuristic, learned");
  }
  if (kind != "learned" && (o.k_option->count() > 0 || o.q_max_option->count() > 0)) {
    throw InputError("--k and --q-max set a learned selector's Q; the " + kind +
                     " planner has none (give --surface, or --selector learned)");
  }
  // Without --surface, learned is the shipped model.
  PlannerSpec spec = o.surface.empty() ? parsePlannerSpec(kind) : learnedPlannerSpec(o.surface);
  CertaintyParams certainty;
  certainty.min_certainty = o.min_certainty;
  spec.nominal_window = o.window;
  spec.random.window = o.window;
  spec.random.certainty = certainty;
  spec.heuristic.window = o.window;
  spec.heuristic.certainty = certainty;
  spec.selector.window = o.window;
  spec.selector.k = o.k;
  // Without --k, a model's own k (chosen by walking when it was trained).
  if (o.k_option->count() == 0) applyModelSelection(spec);
  spec.selector.q_max = o.q_max;
  spec.selector.certainty = certainty;
  return spec;
}

void runScore(const ScoreOptions& o) {
  MapLoadOptions load;
  if (o.resolution_option->count() > 0) load.resolution = o.resolution;
  if (o.origin_option->count() > 0) load.origin = parseVector2(o.origin, "--origin");
  const Eigen::Vector2d nominal = parseVector2(o.nominal, "--nominal");
  const Eigen::Vector3d foot_direction = parseVector3(o.foot_dir, "--foot-dir");
  const std::unique_ptr<FootholdPlanner> planner = makePlanner(plannerSpec(o), o.seed);

  const HeightGrid map = loadHeightGrid(o.map, load);
  CertaintyGrid certainty;
  if (!o.certainty.empty())
    certainty = loadCertaintyGrid(o.certainty, map.geometry(), "--certainty");

  const FootholdQuery query{.map = map,
                            .nominal_xy = nominal,
                            .foot_direction = foot_direction,
                            .certainty = o.certainty.empty() ? nullptr : &certainty};
  SelectionWorkspace workspace;
  const FootholdChoice choice = planner->choose(query, workspace);
  writeScoreTable(o.out, map.geometry(), workspace, choice);

  const int cells = workspace.size() * workspace.size();
  if (choice.found) {
    std::cout << fmt::format(
        "{} planner: chosen cell i={} j={} x={:.4f} y={:.4f} z={:.4f} Q={:.6g} ({} of {} cells "
        "acceptable) -> {}\n",
        planner->name(), choice.cell.row, choice.cell.col, choice.position.x(), choice.position.y(),
        choice.position.z(), choice.q, choice.acceptable_cells, cells, o.out);
    return;
  }
  std::map<std::string_view, int> reasons;
  for (const ExclusionReason reason : workspace.exclusion)
    ++reasons[exclusionName(reason)];
  std::string summary;
  for (const auto& [name, count] : reasons) {
    summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", name, count);
  }
  std::cout << fmt::format(
      "{} planner: no acceptable cell in the {} x {} window around ({:.4f}, {:.4f}) ({}) -> {}\n",
      planner->name(), workspace.size(), workspace.size(), nominal.x(), nominal.y(), summary,
      o.out);
}

}  // namespace

void addScoreCommand(CLI::App& app) {
  auto options = std::make_shared<ScoreOptions>();
  CLI::App* sub = app.add_subcommand(
      "score",
      "Assess the cells of the search window around a nominal foothold and choose one: with "
      "--surface, Q = P(K) + k*K4 from a learned decision surface; with --selector, a baseline "
      "(nominal, random, heuristic). Writes i,j,x,y,K1,K2,K3,K4,Q,excluded,z,chosen per cell "
      "and prints the chosen cell, or that none is acceptable (exit 0 in both cases). See "
      "docs/selection.md.");
  sub->add_option("--map", options->map, "Height map (.csv or .png with YAML sidecar).")
      ->required();
  options->resolution_option = sub->add_option("--resolution", options->resolution,
                                               "Cell side [m] (overrides the sidecar).");
  options->origin_option = sub->add_option("--origin", options->origin,
                                           "Centre x,y of cell (0,0) [m] (overrides the sidecar).");
  sub->add_option("--surface", options->surface,
                  "Decision surface (.json from `learn`) or slip model (.json from `train`); "
                  "default with --selector learned: the shipped model ($FOOTHOLD_MODEL or "
                  "models/learned.json).");
  sub->add_option("--selector", options->selector,
                  "Baseline planner instead of a surface: nominal, random or heuristic.");
  sub->add_option("--nominal", options->nominal, "Nominal foothold x,y [m].")->required();
  sub->add_option("--foot-dir", options->foot_dir,
                  "Foot motion at touch-down fx,fy,fz in the map frame, for K3 (default 0,0,-1).");
  sub->add_option("--window", options->window, "Cells per side of the window, odd (default 15).");
  options->k_option = sub->add_option(
      "--k", options->k,
      "Weight of K4 in Q [1/m], >= 0 (default: the slip model's own, chosen by walking "
      "when it was trained, else 8; learned only).");
  options->q_max_option = sub->add_option(
      "--q-max", options->q_max, "Exclude cells with Q above this (default: none; learned only).");
  CLI::Option* certainty =
      sub->add_option("--certainty", options->certainty,
                      "Certainty grid (CSV/PNG of the map's shape); cells below --min-certainty "
                      "are excluded.");
  sub->add_option("--min-certainty", options->min_certainty,
                  "Smallest acceptable certainty (default 2; with --certainty).")
      ->needs(certainty);
  sub->add_option("--seed", options->seed, "Seed of the random planner (default 1).");
  sub->add_option("--out", options->out, "Output CSV of the per-cell assessment.")->required();
  sub->callback([options] { runScore(*options); });
}

}  // namespace foothold::cli
