#include "foothold/experiments/reproduction.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "foothold/core/directories.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/fnv1a.hpp"
#include "foothold/experiments/fig7_pipeline.hpp"
#include "foothold/harness/progress_line.hpp"
#include "foothold/harness/record_journal.hpp"
#include "foothold/harness/sample_files.hpp"
#include "foothold/harness/sample_journal.hpp"
#include "reproduction_run.hpp"
#include "rocky_journal.hpp"

namespace foothold {
namespace {

using experiments_detail::ReproductionRun;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void say(std::ostream* log, const std::string& line) {
  if (log != nullptr) *log << line << '\n' << std::flush;
}

void addProblems(ReproductionRun& run, std::vector<std::string> problems) {
  for (std::string& p : problems)
    run.problems.push_back(std::move(p));
}

/// Draws figures with the plot tool, when there is one, and counts its time.
class Plotter {
 public:
  Plotter(const ReproduceOptions& options, ReproductionRun& run)
      : status_(findPlotTool(options.plot_script)), run_(run) {
    if (!status_.tool) {
      run.problems.push_back(status_.problem);
      say(options.log,
          fmt::format("figures: {}; the numbers are written all the same", status_.problem));
    }
  }
  [[nodiscard]] const std::optional<PlotTool>& tool() const { return status_.tool; }
  void operator()(const std::vector<std::string>& args) const {
    if (!status_.tool) return;
    const auto t = Clock::now();
    std::string problem = runPlot(*status_.tool, args);
    run_.stages.figures += secondsSince(t);
    if (!problem.empty()) run_.problems.push_back(std::move(problem));
  }

 private:
  PlotToolStatus status_;
  ReproductionRun& run_;
};

// The library's own learned scorer, `--planner learned` (the shipped
// descriptor model), which Fig. 7 and the benchmark walk beside the paper's
// surfaces; when it cannot be loaded that is a problem of the report, not of
// the run, and the planner has no model.
PlannerSpec shippedModelPlanner(ReproductionRun& run) {
  if (run.shipped_model_path.empty()) {  // loaded once, by the first stage that asks
    run.shipped_model_path = defaultLearnedModelPath();
    try {
      run.shipped_model = parsePlannerSpec("learned").model;
      if (!run.shipped_model) {
        run.problems.push_back("no learned-model planner: " + run.shipped_model_path.string() +
                               " is a decision surface, not a descriptor model");
      }
    } catch (const InputError& e) {
      run.problems.push_back(fmt::format("no learned-model planner: {}", std::string(e.what())));
    }
  }
  PlannerSpec spec;
  if (run.shipped_model) {
    spec.kind = PlannerSpec::Kind::kLearned;
    spec.model = run.shipped_model;
    applyModelSelection(spec);
  }
  return spec;
}

// 1–3. Collection, learning and the Fig. 7 comparison on the true terrain.
Fig7PipelineOptions collectAndEvaluate(ReproductionRun& run, const Plotter& plot) {
  const ReproduceOptions& options = run.options;
  const ReproductionPlan& plan = run.plan();
  say(options.log, fmt::format("== collection and the Fig. 7 evaluation ({} plan, seed {}) ==",
                               plan.quick ? "quick" : "full", plan.evaluation.seed));
  Fig7PipelineOptions fig7;
  fig7.out = options.out;
  fig7.random_protocol = plan.random;
  fig7.primitive_protocol = plan.primitives;
  fig7.learning = plan.learning;
  fig7.evaluation = plan.evaluation;
  fig7.jobs = options.jobs;
  fig7.progress = options.progress;
  fig7.stop = options.stop;
  fig7.keep_journal = true;
  if (PlannerSpec model = shippedModelPlanner(run); model.model) {
    model.selector = plan.evaluation.selector;
    applyModelSelection(model);
    fig7.extra_conditions.push_back({"learned-model", std::move(model), false, ""});
  }
  fig7.plots = plot.tool();
  const auto t = Clock::now();
  run.truth = runFig7Pipeline(fig7);
  run.stages.collection = run.truth.collection_time;
  run.stages.evaluation = secondsSince(t) - run.truth.collection_time;
  addProblems(run, run.truth.problems);
  run.best_index = experiments_detail::bestSurface(run.truth.surfaces, run.truth.evaluation);
  return fig7;
}

// The same comparison with the planners on the sensor's map (not in the paper's Fig. 7).
void evaluateOnSensorMap(ReproductionRun& run, Fig7PipelineOptions s) {
  say(run.options.log, "== the Fig. 7 evaluation on the structured-light sensor's map ==");
  s.samples_random = run.truth.samples_random;
  s.samples_primitives = run.truth.samples_primitives;
  s.evaluation.map_source = MapSource::kSensor;
  s.stem = "fig7-sensor";
  const auto t = Clock::now();
  run.sensor = runFig7Pipeline(s);
  run.stages.sensor = secondsSince(t);
  addProblems(run, run.sensor->problems);
}

// Figs. 4, 5 (the samples and the surfaces) and 6 (one window of the best surface).
void drawSurfaceFigures(ReproductionRun& run, const Plotter& plot) {
  const ReproductionPlan& plan = run.plan();
  const std::filesystem::path& out = run.options.out;
  say(run.options.log, "== Figs. 4, 5 and 6, and the learning curves ==");
  for (const auto& [data, suffix] : {std::pair{"primitives", ""}, std::pair{"random", "-random"}}) {
    const std::string surface = (out / "surfaces" / fmt::format("{}-K1K2.json", data)).string();
    std::error_code ec;
    if (!std::filesystem::exists(surface, ec)) continue;
    const std::string samples = data == std::string("primitives")
                                    ? run.truth.samples_primitives.string()
                                    : run.truth.samples_random.string();
    plot({"fig4", "--samples", samples, "--surface", surface, "--out",
          (out / fmt::format("fig4{}.png", suffix)).string(), "--title",
          fmt::format("Fig. 4: {} samples in (K1, K2) and their discretisation", data)});
    plot({"fig5", "--surface", surface, "--out", (out / fmt::format("fig5{}.png", suffix)).string(),
          "--title",
          fmt::format("Fig. 5: decision surface from {} data, degree {}", data,
                      plan.learning.fit.degree)});
  }
  if (run.truth.surfaces.size() > 2 && run.truth.surfaces[2].surface) {
    run.ambiguity = experiments_detail::measureAmbiguity(run.truth.primitive_samples,
                                                         *run.truth.surfaces[2].surface);
  }
  run.learning_curves =
      experiments_detail::learningCurves(plan, run.truth, out / "learning-curve.csv");
  plot({"learning-curve", "--csv", (out / "learning-curve.csv").string(), "--out",
        (out / "learning-curve.png").string()});
  const LearnedSurface* best = run.best();
  if (best == nullptr) return;
  run.window = experiments_detail::windowFigure(plan, *best, out / "fig6-scores.csv");
  if (run.window.written) {
    plot({"fig6", "--scores", (out / "fig6-scores.csv").string(), "--out",
          (out / "fig6.png").string(), "--title",
          fmt::format("Q of {}, k = {}", best->variant.name, plan.evaluation.selector.k)});
  }
}

// The rocky scenario of a stopped reproduction, from OUT/rocky/rocky.journal
// when `resume` and both runs are there (their files were written before the
// journal); otherwise both walks, then the files, then the journal.
RockyScenarioResult rockyScenario(const ReproductionRun& run, const RockyScenarioParams& params) {
  const LearnedSurface& best = *run.best();
  const std::filesystem::path dir = run.options.out / "rocky";
  JournalPlan plan;
  plan.path = dir / "rocky.journal";
  plan.resume = run.options.resume;
  plan.identity = rocky_journal::identity(params, best.variant.name, *best.surface);
  plan.items = 2;
  plan.what = "rocky scenario";
  plan.how_to_continue = "continue it with --resume";
  createDirectories(dir);
  std::error_code ec;
  if (!std::filesystem::exists(dir / "rocky.json", ec)) std::filesystem::remove(plan.path, ec);
  JournaledRun<RockyRun> journal(plan, rocky_journal::runFromJson, rocky_journal::runJson);
  RockyScenarioResult result;
  if (journal.kept().size() == 2) {
    result = prepareRockyScenario(params, best.surface, best.variant.name);
    for (auto [item, into] : {std::pair{0, &result.nominal}, std::pair{1, &result.learned}}) {
      const RockyRun& kept = journal.kept().at(static_cast<std::size_t>(item));
      into->result = kept.result;
      into->highest_foothold = kept.highest_foothold;
    }
    say(run.options.log, fmt::format("rocky: both runs kept from {}", plan.path.string()));
    return result;
  }
  result = runRockyScenario(params, best.surface, best.variant.name, run.options.jobs);
  writeRockyScenario(result, dir);
  journal.append(0, result.nominal);
  journal.append(1, result.learned);
  return result;
}

// Figs. 8–10: the rocky scenario with the best surface, drawn and rendered.
void runRockyStage(ReproductionRun& run, const Plotter& plot) {
  const ReproduceOptions& options = run.options;
  const std::filesystem::path& out = options.out;
  say(options.log, fmt::format("== the rocky scenario (Figs. 8-10), learned surface {} ==",
                               run.best()->variant.name));
  auto t = Clock::now();
  try {
    RockyScenarioParams rocky_params = run.plan().rocky;
    rocky_params.record_scene = rocky_params.record_scene || bool(options.render_walk);
    rocky_params.stop = options.stop;
    run.rocky = rockyScenario(run, rocky_params);
  } catch (const SimulationError& e) {
    run.rocky_error = e.what();
    run.problems.push_back(fmt::format("rocky scenario: the simulation diverged: {}", e.what()));
  }
  run.stages.rocky = secondsSince(t);
  if (!run.rocky) return;
  if (plot.tool()) {
    t = Clock::now();
    addProblems(run, plotRockyScenario(*plot.tool(), out / "rocky", out));
    run.stages.figures += secondsSince(t);
  }
  if (options.render_walk) {
    t = Clock::now();
    for (const char* walk : {"nominal", "learned"}) {
      try {
        options.render_walk(out / "rocky" / walk, out / fmt::format("rocky-{}-3d.png", walk));
      } catch (const std::exception& e) {
        run.problems.push_back(fmt::format("3-D image of the rocky {} run: {}", walk, e.what()));
      }
    }
    run.stages.figures += secondsSince(t);
  }
}

// The terrain-family benchmark (not in the paper), with the best surface.
void runGauntletStage(ReproductionRun& run, const Plotter& plot) {
  const ReproduceOptions& options = run.options;
  const ReproductionPlan& plan = run.plan();
  say(options.log,
      fmt::format("== the terrain-family benchmark, {} walks per family and planner ==",
                  plan.gauntlet_walks));
  const auto t = Clock::now();
  GauntletOptions g;
  g.walks = plan.gauntlet_walks;
  g.families = plan.gauntlet_families;
  g.seed = plan.evaluation.seed;
  g.jobs = options.jobs;
  for (const char* name : {"nominal", "random", "heuristic"})
    g.planners.push_back({name, parsePlannerSpec(name)});
  if (const LearnedSurface* best = run.best()) {
    PlannerSpec learned;
    learned.kind = PlannerSpec::Kind::kLearned;
    learned.surface = best->surface;
    learned.selector = plan.evaluation.selector;
    g.planners.push_back({"learned", learned});
  }
  std::uint64_t model_digest = 0;
  if (PlannerSpec model = shippedModelPlanner(run); model.model) {
    model_digest = fnv1a64(model.model->toJson());
    g.planners.push_back({"learned-model", std::move(model)});
  }
  ProgressLine line(options.progress, "gauntlet");
  g.progress = [&line](std::size_t done, std::size_t total) {
    line.update(done, total, 0, "walks");
  };
  g.stop_requested = [&options] { return options.stop != nullptr && options.stop->load(); };
  // Walk by walk, like the collections: a stopped or killed run continues
  // from the journal when run again with the same directory.
  const std::filesystem::path dir = options.out / "gauntlet";
  createDirectories(dir);
  g.journal = dir / "gauntlet.journal";
  g.resume = options.resume;
  g.journal_context = fmt::format("reproduce; learned={}; learned-model={:016x}",
                                  run.best() ? run.best()->variant.name : "none", model_digest);
  run.gauntlet = runGauntlet(g);
  line.finish();
  writeGauntlet(*run.gauntlet, dir);
  run.stages.gauntlet = secondsSince(t);
  const auto tf = Clock::now();
  addProblems(run, writeGauntletReport(*run.gauntlet, dir, plot.tool()));
  run.stages.figures += secondsSince(tf);
}

}  // namespace

ReproductionPlan reproductionPlan(bool quick, std::uint64_t seed) {
  ReproductionPlan plan;
  plan.quick = quick;
  plan.random = defaultCollectionProtocol(CollectionStrategy::kRandom, quick);
  plan.primitives = defaultCollectionProtocol(CollectionStrategy::kPrimitives, quick);
  if (!quick) {
    plan.random.trials = 200;
    plan.primitives.trials = 2 * plan.primitives.primitives.configurationCount();
  }
  plan.random.seed = seed;
  plan.primitives.seed = seed;
  plan.evaluation.seed = seed;
  plan.evaluation.runs = quick ? 3 : 10;
  plan.evaluation.distance = quick ? 0.5 : 1.0;
  plan.rocky.terrain_seed = seed;
  plan.rocky.seed = seed;
  plan.gauntlet_walks = gauntletWalks(quick);
  return plan;
}

namespace {

// Without --resume, a stopped run's journal is refused before any work, so
// that its walks are neither silently continued nor silently thrown away.
void refuseAStoppedRun(const ReproduceOptions& options) {
  if (options.resume) return;
  std::vector<std::string> left;
  for (const std::filesystem::path& journal : reproductionJournals(options.out)) {
    std::error_code ec;
    if (std::filesystem::exists(journal, ec)) left.push_back(journal.string());
  }
  if (left.empty()) return;
  throw InputError(fmt::format(
      "{} holds a stopped reproduction (journal{} {}); continue it with --resume and the same "
      "options, or delete {} to start afresh",
      options.out.string(), left.size() == 1 ? "" : "s", fmt::join(left, ", "),
      left.size() == 1 ? "it" : "them"));
}

}  // namespace

std::vector<std::filesystem::path> reproductionJournals(const std::filesystem::path& out) {
  return {sampleJournalPath(out / "samples-random.csv"),
          sampleJournalPath(out / "samples-primitives.csv"),
          out / "fig7.journal",
          out / "fig7-sensor.journal",
          out / "rocky" / "rocky.journal",
          out / "gauntlet" / "gauntlet.journal"};
}

ReproduceResult reproducePaper(const ReproduceOptions& options) {
  const auto start = Clock::now();
  refuseAStoppedRun(options);
  createDirectories(options.out);
  ReproductionRun run(options);
  const Plotter plot(options, run);
  const Fig7PipelineOptions fig7 = collectAndEvaluate(run, plot);
  if (run.plan().sensor_evaluation) evaluateOnSensorMap(run, fig7);
  drawSurfaceFigures(run, plot);
  if (run.best() != nullptr) {
    runRockyStage(run, plot);
  } else {
    run.problems.push_back("no learned surface could be fitted: no Fig. 6 and no rocky scenario");
  }
  if (run.plan().gauntlet_walks > 0) runGauntletStage(run, plot);

  ReproduceResult result;
  result.findings = experiments_detail::paperFindings(run);
  run.wall_time = secondsSince(start);
  result.wall_time = run.wall_time;
  result.report = experiments_detail::writeReproductionReport(run, result.findings);
  result.problems = run.problems;
  // Done: nothing is left to resume.
  for (const std::filesystem::path& journal : reproductionJournals(options.out)) {
    std::error_code ec;
    std::filesystem::remove(journal, ec);
  }
  say(options.log, fmt::format("report: {}", result.report.string()));
  return result;
}

}  // namespace foothold
