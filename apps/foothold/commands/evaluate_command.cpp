// `foothold evaluate`: the Fig. 7 comparison — learn the four decision
// surfaces from collected samples (collecting them first if none are given)
// and walk every condition over the same rough terrains (docs/experiments.md).
// The work is foothold::runFig7Pipeline (experiments).
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "commands.hpp"
#include "foothold/core/error.hpp"
#include "foothold/experiments/fig7_pipeline.hpp"
#include "foothold/harness/walk_run.hpp"

namespace foothold::cli {
namespace {

struct EvaluateOptions {
  int runs = EvaluationProtocol{}.runs;
  int jobs = 0;
  std::uint64_t seed = 1;
  std::string samples_random;
  std::string samples_primitives;
  double distance = EvaluationProtocol{}.distance;
  std::string map_source = "truth";
  int bins = DiscretiserParams{}.bins_per_axis;
  int degree = FitOptions{}.degree;
  bool quick = false;
  std::vector<std::string> planners;
  std::string plots;
  std::string out;
};

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.4f}", v) : "nan";
}

// A `--planner` condition: the shipped descriptor model for "learned"
// (named learned-model, apart from the paper's learned surfaces), else a
// surface or model file named by its stem.
EvaluationCondition extraCondition(const std::string& spec, const EvaluationProtocol& protocol) {
  EvaluationCondition c;
  c.planner = parsePlannerSpec(spec);
  if (c.planner.kind != PlannerSpec::Kind::kLearned) {
    throw InputError("--planner: '" + spec +
                     "' is walked already; give learned or a surface or model file");
  }
  c.planner.selector = protocol.selector;
  applyModelSelection(c.planner);
  c.name = spec == "learned" ? "learned-model" : std::filesystem::path(spec).stem().string();
  return c;
}

void runEvaluate(const EvaluateOptions& o) {
  if (o.samples_random.empty() != o.samples_primitives.empty()) {
    throw InputError("evaluate: give both --samples-random and --samples-primitives, or neither");
  }
  Fig7PipelineOptions options;
  options.out = o.out;
  if (!o.samples_random.empty()) {
    options.samples_random = o.samples_random;
    options.samples_primitives = o.samples_primitives;
  }
  options.random_protocol = defaultCollectionProtocol(CollectionStrategy::kRandom, o.quick);
  options.primitive_protocol = defaultCollectionProtocol(CollectionStrategy::kPrimitives, o.quick);
  options.random_protocol.seed = o.seed;
  options.primitive_protocol.seed = o.seed;
  options.learning.bins.bins_per_axis = o.bins;
  options.learning.bins.validate();
  options.learning.fit.degree = o.degree;
  options.learning.fit.validate();
  options.evaluation.seed = o.seed;
  options.evaluation.runs = o.runs;
  options.evaluation.distance = o.distance;
  options.evaluation.map_source = parseMapSource(o.map_source);
  options.jobs = o.jobs;
  for (const std::string& spec : o.planners)
    options.extra_conditions.push_back(extraCondition(spec, options.evaluation));
  if (::isatty(::fileno(stderr)) != 0) options.progress = &std::cerr;
  const PlotToolStatus plots =
      findPlotTool(o.plots.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.plots));
  options.plots = plots.tool;

  const InterruptFlag interrupt;
  options.stop = interrupt.flag();
  const Fig7PipelineResult r = runFig7Pipeline(options);
  for (const LearnedSurface& s : r.surfaces) {
    if (!s.surface)
      std::cout << fmt::format("surface {} not learned: {}\n", s.variant.name, s.error);
  }
  std::cout << fmt::format("{:<20}{:>5}{:>17}{:>16}{:>11}{:>7}{:>15}\n", "condition", "runs",
                           "mean_total_slip", "std_total_slip", "mean_slip", "falls",
                           "not_achievable");
  for (const ConditionSummary& c : r.evaluation.conditions) {
    std::cout << fmt::format("{:<20}{:>5}{:>17}{:>16}{:>11}{:>7}{:>15}\n", c.name, c.runs,
                             number(c.mean_total_slip), number(c.std_total_slip),
                             number(c.mean_slip), c.falls, c.steps_not_achievable);
  }
  if (!plots.tool) std::cout << "no figure: " << plots.problem << '\n';
  for (const std::string& p : r.problems)
    std::cout << "figure problem: " << p << '\n';
  std::cout << fmt::format("evaluate: {} walks in {:.1f} s -> {}/fig7.csv, fig7.json{}\n",
                           r.evaluation.conditions.size() * static_cast<std::size_t>(o.runs),
                           r.evaluation.wall_time, o.out,
                           plots.tool && r.problems.empty() ? ", fig7.png" : "");
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand(
      "evaluate",
      "The comparison of the paper's Fig. 7: learn four decision surfaces (random-terrain and "
      "primitive data, each with K1,K2 and K1,K2,K3) from sample files (collected first when "
      "none are given), walk flat ground, nominal, random, heuristic and the four learned "
      "conditions over the same rough terrains, and write OUT/fig7.csv, fig7.json, fig7.png and "
      "OUT/surfaces/*.json. See docs/experiments.md.");
  sub->add_option("--runs", options->runs, "Runs (terrains) per condition (default 3).");
  sub->add_option("--jobs", options->jobs, "Worker threads (default 0: one per core).")
      ->check(atLeast(0));
  sub->add_option("--seed", options->seed,
                  "Base seed of the terrains and walks, and of a collection run here (default 1).");
  sub->add_option("--samples-random", options->samples_random,
                  "Samples of `collect --strategy random` (default: collect into OUT).");
  sub->add_option("--samples-primitives", options->samples_primitives,
                  "Samples of `collect --strategy primitives` (default: collect into OUT).");
  sub->add_option("--distance", options->distance, "Straight walk per run [m] (default 1.0).");
  sub->add_option("--map-source", options->map_source,
                  "truth (default) or sensor: what every planner reads.");
  sub->add_option("--bins", options->bins, "Bins per input axis of the learning (default 10).");
  sub->add_option("--degree", options->degree, "Polynomial degree (default 3).");
  sub->add_flag("--quick", options->quick,
                "When collecting here, use the small protocols of `reproduce --quick`.");
  sub->add_option("--planner", options->planners,
                  "Also walk this learned planner as a condition (repeatable): learned (the "
                  "shipped descriptor model, condition learned-model) or a surface or model "
                  ".json file (condition named by its stem).");
  sub->add_option("--plots", options->plots,
                  "The figure script (default: $FOOTHOLD_PLOTS, else scripts/plots of the source "
                  "tree).");
  sub->add_option("--out", options->out, "Output directory (created).")->required();
  sub->callback([options] { runEvaluate(*options); });
}

}  // namespace foothold::cli
