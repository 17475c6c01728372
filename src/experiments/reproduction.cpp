#include "foothold/experiments/reproduction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <system_error>
#include <thread>

#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"
#include "foothold/experiments/experiment_seeds.hpp"
#include "foothold/experiments/fig7_pipeline.hpp"
#include "foothold/experiments/parallel_trials.hpp"
#include "foothold/experiments/progress_line.hpp"
#include "foothold/experiments/sample_files.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/selection/foothold_selector.hpp"
#include "foothold/selection/score_table.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "json_fields.hpp"

#ifndef FOOTHOLD_VERSION
#define FOOTHOLD_VERSION "unknown"
#endif

namespace foothold {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string fixed(double v, int digits = 3) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}

void say(std::ostream* log, const std::string& line) {
  if (log != nullptr) *log << line << '\n' << std::flush;
}

void createDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(fmt::format("cannot create directory '{}'", dir.string()));
  }
}

// ---- Fig. 4/5: how ambiguous the point cloud is --------------------------

struct Ambiguity {
  double within_share = 0.0;  // within-bin sum of squares / total sum of squares
  double within_sd = 0.0;     // pooled within-bin standard deviation of slip
  double between_sd = 0.0;    // standard deviation of the bin means (sample-weighted)
  std::size_t bins = 0;
  std::size_t samples = 0;
};

// Bins the samples as discretiseSamples does (the surface's bounds and bin
// count) and splits the variance of slip into within- and between-bin parts.
Ambiguity measureAmbiguity(const SampleSet& samples, const DecisionSurface& surface) {
  const TrainingPoints& tp = surface.trainingPoints();
  const int bins = std::max(tp.bins_per_axis, 1);
  const std::vector<TerrainInput>& inputs = surface.inputs();
  std::map<std::vector<int>, std::pair<double, std::size_t>> sums;
  std::vector<std::vector<int>> keys(samples.size());
  double total = 0.0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    std::vector<int> key(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      const double width = (tp.upper[ii] - tp.lower[ii]) / bins;
      const double v = inputValue(samples.samples[s].k, inputs[i]);
      const int b = width > 0.0 ? static_cast<int>(std::floor((v - tp.lower[ii]) / width)) : 0;
      key[i] = std::clamp(b, 0, bins - 1);
    }
    auto& [sum, count] = sums[key];
    sum += samples.samples[s].slip;
    ++count;
    total += samples.samples[s].slip;
    keys[s] = std::move(key);
  }
  Ambiguity a;
  a.samples = samples.size();
  a.bins = sums.size();
  if (samples.size() < 2) return a;
  const double mean = total / static_cast<double>(samples.size());
  double within = 0.0, all = 0.0;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto& [sum, count] = sums[keys[s]];
    const double bin_mean = sum / static_cast<double>(count);
    const double slip = samples.samples[s].slip;
    within += (slip - bin_mean) * (slip - bin_mean);
    all += (slip - mean) * (slip - mean);
  }
  a.within_share = all > 0.0 ? within / all : 0.0;
  const double n = static_cast<double>(samples.size());
  a.within_sd =
      samples.size() > a.bins ? std::sqrt(within / (n - static_cast<double>(a.bins))) : 0.0;
  a.between_sd = std::sqrt(std::max(0.0, all - within) / n);
  return a;
}

// ---- Fig. 6: one window ---------------------------------------------------

struct WindowFigure {
  Eigen::Vector2d nominal = Eigen::Vector2d::Zero();
  FootholdChoice choice;
  int cells = 0;
  std::string surface;
  bool written = false;
};

// The window around the roughest nominal foothold (largest K2 of the nominal
// cell) of the left front leg along the first evaluation run's straight
// walk, assessed by the best surface.
WindowFigure windowFigure(const ReproductionPlan& plan, const LearnedSurface& best,
                          const std::filesystem::path& csv) {
  WindowFigure figure;
  figure.surface = best.variant.name;
  const EvaluationProtocol& e = plan.evaluation;
  const HeightGrid terrain =
      generateRoughTerrain(terrainGeometry(e.terrain_size), e.rough,
                           deriveSeed(e.seed, SeedStream::kEvaluationTerrain, 0));
  const HexapodModel model;
  const Eigen::Vector3d start = defaultStart(terrain, model, SimulationParams{});
  const Eigen::Vector2d foot = model.stance().feet[kLegLF];
  double roughest = -1.0;
  for (double dx = 0.0; dx <= e.distance + 1e-9; dx += 0.01) {
    const Eigen::Vector2d p(start.x() + foot.x() + dx, start.y() + foot.y());
    const std::optional<CellIndex> cell = cellContaining(terrain.geometry(), p);
    if (!cell) continue;
    const double k2 = coefficientK2(terrain, *cell);
    if (std::isfinite(k2) && k2 > roughest) {
      roughest = k2;
      figure.nominal = p;
    }
  }
  if (roughest < 0.0) return figure;
  const double touchdown = GaitParams{}.touchdown_angle;
  const Eigen::Vector3d f(std::cos(touchdown), 0.0, -std::sin(touchdown));
  FootholdSelector selector(best.surface, e.selector);
  SelectionWorkspace workspace;
  const FootholdQuery query{.map = terrain, .nominal_xy = figure.nominal, .foot_direction = f};
  figure.choice = selector.choose(query, workspace);
  figure.cells = workspace.size() * workspace.size();
  writeScoreTable(csv, terrain.geometry(), workspace, figure.choice);
  figure.written = true;
  return figure;
}

// ---- Findings -------------------------------------------------------------

std::string comparisonLines(const std::vector<Comparison>& comparisons) {
  std::string text;
  for (const Comparison& c : comparisons) {
    if (!text.empty()) text += "; ";
    text += fmt::format("{} ({})", c.text(), toString(c.verdict));
  }
  return text;
}

Finding comparisonFinding(std::string id, std::string figure, std::string paper,
                          const EvaluationResult& result,
                          const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<Comparison> comparisons;
  std::vector<Verdict> verdicts;
  for (const auto& [better, worse] : pairs) {
    comparisons.push_back(compareConditions(result, better, worse));
    verdicts.push_back(comparisons.back().verdict);
  }
  Finding f;
  f.id = std::move(id);
  f.figure = std::move(figure);
  f.paper = std::move(paper);
  f.measured =
      fmt::format("accumulated slippage, paired over runs: {}", comparisonLines(comparisons));
  f.verdict = combineVerdicts(verdicts);
  f.rule =
      "paired runs: reproduced when the mean difference is negative with t <= -2 (n >= 2) and no "
      "more falls; partly when negative otherwise; all comparisons of a finding must hold";
  return f;
}

const LearnedSurface* bestSurface(const std::vector<LearnedSurface>& surfaces,
                                  const EvaluationResult& result) {
  const LearnedSurface* best = nullptr;
  const ConditionSummary* best_summary = nullptr;
  for (const LearnedSurface& s : surfaces) {
    const ConditionSummary* c = result.find(s.variant.name);
    if (!s.surface || c == nullptr || c->runs == 0) continue;
    if (best == nullptr || c->falls < best_summary->falls ||
        (c->falls == best_summary->falls && c->mean_total_slip < best_summary->mean_total_slip)) {
      best = &s;
      best_summary = c;
    }
  }
  return best;
}

// ---- The report -----------------------------------------------------------

struct Stages {
  double collection = 0.0, evaluation = 0.0, sensor = 0.0, figures = 0.0, rocky = 0.0,
         gauntlet = 0.0;
};

std::string markdownEscape(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string fig7Table(const EvaluationResult& r) {
  std::string t =
      "| condition | runs | accumulated slippage (mean ± std) | mean slip per stance | falls | "
      "steps not achievable |\n|---|---|---|---|---|---|\n";
  for (const ConditionSummary& c : r.conditions) {
    if (!c.unavailable.empty()) {
      t += fmt::format("| {} | 0 | {} | | | |\n", c.name, markdownEscape(c.unavailable));
      continue;
    }
    t += fmt::format("| {} | {} | {} ± {} | {} | {} | {} |\n", c.name, c.runs,
                     fixed(c.mean_total_slip), fixed(c.std_total_slip), fixed(c.mean_slip, 4),
                     c.falls, c.steps_not_achievable);
  }
  return t;
}

std::string image(const std::filesystem::path& dir, const std::string& file,
                  const std::string& caption) {
  std::error_code ec;
  if (std::filesystem::exists(dir / file, ec)) return fmt::format("![{}]({})\n", caption, file);
  return fmt::format("*{} not drawn (see Problems).*\n", caption);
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

ReproduceResult reproducePaper(const ReproduceOptions& options) {
  const auto start = Clock::now();
  const ReproductionPlan& plan = options.plan;
  const std::filesystem::path& out = options.out;
  createDirectory(out);
  ReproduceResult result;
  Stages stages;

  const PlotToolStatus plots = findPlotTool(options.plot_script);
  if (!plots.tool) {
    result.problems.push_back(plots.problem);
    say(options.log,
        fmt::format("figures: {}; the numbers are written all the same", plots.problem));
  }
  const auto plot = [&](const std::vector<std::string>& args) {
    if (!plots.tool) return;
    const auto t = Clock::now();
    std::string problem = runPlot(*plots.tool, args);
    stages.figures += secondsSince(t);
    if (!problem.empty()) result.problems.push_back(std::move(problem));
  };

  // 1–3. Collection, learning and the Fig. 7 comparison on the true terrain.
  say(options.log, fmt::format("== collection and the Fig. 7 evaluation ({} plan, seed {}) ==",
                               plan.quick ? "quick" : "full", plan.evaluation.seed));
  Fig7PipelineOptions fig7;
  fig7.out = out;
  fig7.random_protocol = plan.random;
  fig7.primitive_protocol = plan.primitives;
  fig7.learning = plan.learning;
  fig7.evaluation = plan.evaluation;
  fig7.jobs = options.jobs;
  fig7.progress = options.progress;
  fig7.stop = options.stop;
  fig7.plots = plots.tool;
  auto t = Clock::now();
  const Fig7PipelineResult truth = runFig7Pipeline(fig7);
  stages.collection = truth.collection_time;
  stages.evaluation = secondsSince(t) - truth.collection_time;
  result.problems.insert(result.problems.end(), truth.problems.begin(), truth.problems.end());
  const EvaluationResult& fig7_result = truth.evaluation;

  // The sensor map (not in the paper's Fig. 7).
  std::optional<Fig7PipelineResult> sensor;
  if (plan.sensor_evaluation) {
    say(options.log, "== the Fig. 7 evaluation on the structured-light sensor's map ==");
    Fig7PipelineOptions s = fig7;
    s.samples_random = truth.samples_random;
    s.samples_primitives = truth.samples_primitives;
    s.evaluation.map_source = MapSource::kSensor;
    s.stem = "fig7-sensor";
    t = Clock::now();
    sensor = runFig7Pipeline(s);
    stages.sensor = secondsSince(t);
    result.problems.insert(result.problems.end(), sensor->problems.begin(), sensor->problems.end());
  }

  // Figs. 4 and 5.
  say(options.log, "== Figs. 4, 5 and 6 ==");
  const std::vector<TerrainInput> all_inputs{TerrainInput::kK1, TerrainInput::kK2,
                                             TerrainInput::kK3};
  const SampleSet primitive_samples = loadSampleSet(truth.samples_primitives, all_inputs);
  const SampleSet random_samples = loadSampleSet(truth.samples_random, all_inputs);
  for (const auto& [data, suffix] : {std::pair{"primitives", ""}, std::pair{"random", "-random"}}) {
    const std::string surface = (out / "surfaces" / fmt::format("{}-K1K2.json", data)).string();
    std::error_code ec;
    if (!std::filesystem::exists(surface, ec)) continue;
    const std::string samples = data == std::string("primitives")
                                    ? truth.samples_primitives.string()
                                    : truth.samples_random.string();
    plot({"fig4", "--samples", samples, "--surface", surface, "--out",
          (out / fmt::format("fig4{}.png", suffix)).string(), "--title",
          fmt::format("Fig. 4: {} samples in (K1, K2) and their discretisation", data)});
    plot({"fig5", "--surface", surface, "--out", (out / fmt::format("fig5{}.png", suffix)).string(),
          "--title",
          fmt::format("Fig. 5: decision surface from {} data, degree {}", data,
                      plan.learning.fit.degree)});
  }
  std::optional<Ambiguity> ambiguity;
  if (truth.surfaces.size() > 2 && truth.surfaces[2].surface) {
    ambiguity = measureAmbiguity(primitive_samples, *truth.surfaces[2].surface);
  }

  // Fig. 6 and the best surface.
  const LearnedSurface* best = bestSurface(truth.surfaces, fig7_result);
  WindowFigure window;
  if (best != nullptr) {
    window = windowFigure(plan, *best, out / "fig6-scores.csv");
    if (window.written) {
      plot({"fig6", "--scores", (out / "fig6-scores.csv").string(), "--out",
            (out / "fig6.png").string(), "--title",
            fmt::format("Q of {}, k = {}", best->variant.name, plan.evaluation.selector.k)});
    }
  }

  // Figs. 8–10.
  std::optional<RockyScenarioResult> rocky;
  std::string rocky_error;
  if (best != nullptr) {
    say(options.log, fmt::format("== the rocky scenario (Figs. 8-10), learned surface {} ==",
                                 best->variant.name));
    t = Clock::now();
    try {
      RockyScenarioParams rocky_params = plan.rocky;
      rocky_params.record_scene = rocky_params.record_scene || bool(options.render_walk);
      rocky = runRockyScenario(rocky_params, best->surface, best->variant.name, options.jobs);
    } catch (const SimulationError& e) {
      rocky_error = e.what();
      result.problems.push_back(
          fmt::format("rocky scenario: the simulation diverged: {}", e.what()));
    }
    if (rocky) writeRockyScenario(*rocky, out / "rocky");
    stages.rocky = secondsSince(t);
    if (rocky && plots.tool) {
      t = Clock::now();
      for (std::string& p : plotRockyScenario(*plots.tool, out / "rocky", out)) {
        result.problems.push_back(std::move(p));
      }
      stages.figures += secondsSince(t);
    }
    if (rocky && options.render_walk) {
      t = Clock::now();
      for (const char* run : {"nominal", "learned"}) {
        try {
          options.render_walk(out / "rocky" / run, out / fmt::format("rocky-{}-3d.png", run));
        } catch (const std::exception& e) {
          result.problems.push_back(
              fmt::format("3-D image of the rocky {} run: {}", run, e.what()));
        }
      }
      stages.figures += secondsSince(t);
    }
  } else {
    result.problems.push_back(
        "no learned surface could be fitted: no Fig. 6 and no rocky scenario");
  }

  // ---- The terrain-family benchmark (not in the paper), with the best surface ----
  std::optional<GauntletResult> gauntlet;
  if (plan.gauntlet_walks > 0) {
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
    if (best != nullptr) {
      PlannerSpec learned;
      learned.kind = PlannerSpec::Kind::kLearned;
      learned.surface = best->surface;
      learned.selector = plan.evaluation.selector;
      g.planners.push_back({"learned", learned});
    }
    ProgressLine line(options.progress, "gauntlet");
    g.progress = [&line](std::size_t done, std::size_t total) {
      line.update(done, total, 0, "walks");
    };
    g.stop_requested = [&options] { return options.stop != nullptr && options.stop->load(); };
    gauntlet = runGauntlet(g);
    line.finish();
    createDirectory(out / "gauntlet");
    writeGauntlet(*gauntlet, out / "gauntlet");
    stages.gauntlet = secondsSince(t);
    const auto tf = Clock::now();
    for (std::string& p : writeGauntletReport(*gauntlet, out / "gauntlet", plots.tool))
      result.problems.push_back(std::move(p));
    stages.figures += secondsSince(tf);
  }

  // ---- Findings ----
  std::vector<Finding>& findings = result.findings;
  {
    Finding f;
    f.id = "fig4.ambiguous_samples";
    f.figure = "Figs. 4, 5";
    f.paper =
        "The raw point cloud is ambiguous: feet on cells with the same (K1, K2) slip by different "
        "amounts, so the samples are discretised into bin means before the fit (§V-B)";
    if (ambiguity) {
      f.measured = fmt::format(
          "primitive data, {} samples in {} non-empty (K1, K2) bins: {:.0f}% of the slip variance "
          "lies within bins (within-bin sd {:.3f}, sd of the bin means {:.3f})",
          ambiguity->samples, ambiguity->bins, 100.0 * ambiguity->within_share,
          ambiguity->within_sd, ambiguity->between_sd);
      f.verdict = ambiguity->within_share >= 0.25   ? Verdict::kReproduced
                  : ambiguity->within_share >= 0.05 ? Verdict::kPartly
                                                    : Verdict::kNotReproduced;
    } else {
      f.measured = "the primitives-K1K2 surface could not be fitted";
    }
    f.rule = "reproduced when >= 25% of the slip variance is within bins, partly from 5%";
    findings.push_back(std::move(f));
  }
  findings.push_back(comparisonFinding(
      "fig7.primitives_beat_random_data", "Fig. 7",
      "Surfaces learned from the ground primitives give less slippage than those learned from "
      "random-terrain data",
      fig7_result, {{"primitives-K1K2", "random-K1K2"}, {"primitives-K1K2K3", "random-K1K2K3"}}));
  findings.push_back(comparisonFinding(
      "fig7.k3_helps", "Fig. 7",
      "With K1, K2 and K3 the results are slightly better than with K1 and K2 only", fig7_result,
      {{"random-K1K2K3", "random-K1K2"}, {"primitives-K1K2K3", "primitives-K1K2"}}));
  findings.push_back(comparisonFinding(
      "fig7.learned_beat_random", "Fig. 7",
      "Every learned variant gives less slippage than random footholds", fig7_result,
      {{"random-K1K2", "random"},
       {"random-K1K2K3", "random"},
       {"primitives-K1K2", "random"},
       {"primitives-K1K2K3", "random"}}));
  findings.push_back(comparisonFinding(
      "fig7.learned_beat_nominal", "Fig. 7 (extra)",
      "Learned footholds reduce slippage against nominal footholds on rough terrain (a "
      "requirement of this reproduction beyond the paper's comparison, which is with flat "
      "ground and random footholds)",
      fig7_result,
      {{"random-K1K2", "nominal"},
       {"random-K1K2K3", "nominal"},
       {"primitives-K1K2", "nominal"},
       {"primitives-K1K2K3", "nominal"}}));
  if (best != nullptr) {
    findings.push_back(comparisonFinding(
        "fig7.learned_vs_heuristic", "Fig. 7 (extra)",
        fmt::format("Not in the paper: the best learned surface ({}) against a hand-written expert "
                    "rule (the heuristic planner)",
                    best->variant.name),
        fig7_result, {{best->variant.name, "heuristic"}}));
    if (sensor) {
      findings.push_back(comparisonFinding(
          "fig7.sensor_map", "Fig. 7 (extra)",
          fmt::format("Not in the paper's Fig. 7 (which used the true map): with the planners "
                      "reading the structured-light sensor's CAS map, the best surface ({}) "
                      "still beats random and nominal footholds",
                      best->variant.name),
          sensor->evaluation, {{best->variant.name, "random"}, {best->variant.name, "nominal"}}));
    }
  }
  if (!rocky_error.empty()) {
    Finding f;
    f.id = "fig9.rocky_scenario";
    f.figure = "Figs. 8-10";
    f.paper = "Without selection the robot falls on the rocky terrain; with it, it walks through";
    f.measured = fmt::format("no result: the simulation diverged ({})", rocky_error);
    f.verdict = Verdict::kNotReproduced;
    f.rule = "a scenario without a result cannot reproduce anything";
    findings.push_back(std::move(f));
  }
  if (rocky) {
    const WalkResult& n = rocky->nominal.result;
    const WalkResult& l = rocky->learned.result;
    const auto deg = [](double rad) { return rad * kRadToDeg; };
    {
      Finding f;
      f.id = "fig9.nominal_falls";
      f.figure = "Figs. 9, 10";
      f.paper =
          "Without foothold selection the robot falls on the rocky terrain and ends heading -64° "
          "instead of the commanded 45°";
      f.measured = fmt::format(
          "nominal footholds: {}; final heading {:.1f}° (commanded {:.1f}°, error {:+.1f}°); "
          "largest orientation error {:.1f}°",
          n.fell ? fmt::format("fell at {:.1f} s", n.fall_time) : std::string("did not fall"),
          deg(n.final_heading), deg(n.commanded_heading), deg(n.heading_error),
          deg(n.max_orientation_error));
      const bool off = std::abs(n.heading_error) > 20.0 * kDegToRad;
      f.verdict = n.fell && off   ? Verdict::kReproduced
                  : n.fell || off ? Verdict::kPartly
                                  : Verdict::kNotReproduced;
      f.rule =
          "reproduced when it falls and ends more than 20° off the commanded heading; partly "
          "for one of the two";
      findings.push_back(std::move(f));
    }
    {
      Finding f;
      f.id = "fig9.learned_walks_through";
      f.figure = "Figs. 9, 10";
      f.paper =
          "With foothold selection the robot does not fall, its path is smooth and the heading "
          "error at the end is only 5°";
      f.measured = fmt::format(
          "{}: {}; final heading {:.1f}° (error {:+.1f}°); largest orientation error {:.1f}° "
          "(nominal {:.1f}°); distance {:.2f} m",
          rocky->surface_name,
          l.fell ? fmt::format("fell at {:.1f} s", l.fall_time)
                 : std::string(l.completed ? "completed without falling" : "did not fall"),
          deg(l.final_heading), deg(l.heading_error), deg(l.max_orientation_error),
          deg(n.max_orientation_error), l.distance);
      f.verdict = l.fell ? Verdict::kNotReproduced
                  : std::abs(l.heading_error) <= 10.0 * kDegToRad && l.completed
                      ? Verdict::kReproduced
                      : Verdict::kPartly;
      f.rule =
          "reproduced when it completes the path without falling and ends within 10° of the "
          "commanded heading; partly when it does not fall but misses that; not reproduced "
          "when it falls";
      findings.push_back(std::move(f));
    }
    {
      double tallest = 0.0;
      for (const Rock& rock : rocky->terrain.rocks)
        tallest = std::max(tallest, rock.height);
      Finding f;
      f.id = "fig8.obstacles_stepped";
      f.figure = "Fig. 8";
      f.paper =
          "The map holds obstacles over 13 cm high; the robot passes by the highest rocks and "
          "steps on obstacles only 6.5 cm high";
      f.measured = fmt::format(
          "tallest rock {:.1f} cm; highest foothold with selection {:.1f} cm, without {:.1f} cm "
          "(the corridor along the path holds stones up to 6.5 cm by construction)",
          100.0 * tallest, 100.0 * rocky->learned.highest_foothold,
          100.0 * rocky->nominal.highest_foothold);
      f.verdict = tallest > 0.13 && rocky->learned.highest_foothold <= 0.07
                      ? Verdict::kReproduced
                      : (rocky->learned.highest_foothold <= 0.07 ? Verdict::kPartly
                                                                 : Verdict::kNotReproduced);
      f.rule =
          "reproduced when the map has rocks over 13 cm and no foothold with selection is "
          "above 7 cm";
      findings.push_back(std::move(f));
    }
  }

  // ---- report.json ----
  result.wall_time = secondsSince(start);
  const auto sidecar = [](const std::filesystem::path& p) {
    try {
      return std::optional<SampleFileInfo>(readSampleSidecar(p));
    } catch (const InputError&) {
      return std::optional<SampleFileInfo>();
    }
  };
  const std::optional<SampleFileInfo> random_info = sidecar(truth.samples_random);
  const std::optional<SampleFileInfo> primitive_info = sidecar(truth.samples_primitives);
  nlohmann::json j;
  j["foothold_version"] = FOOTHOLD_VERSION;
  j["plan"] = plan.quick ? "quick" : "full";
  j["seed"] = plan.evaluation.seed;
  j["jobs"] = resolveJobs(options.jobs);
  j["wall_time_s"] = result.wall_time;
  j["stage_wall_time_s"] = {
      {"collection", stages.collection}, {"learning_and_fig7", stages.evaluation},
      {"fig7_sensor", stages.sensor},    {"rocky", stages.rocky},
      {"gauntlet", stages.gauntlet},     {"figures", stages.figures}};
  nlohmann::json fj = nlohmann::json::array();
  for (const Finding& f : findings) {
    fj.push_back({{"id", f.id},
                  {"figure", f.figure},
                  {"paper", f.paper},
                  {"measured", f.measured},
                  {"verdict", std::string(toString(f.verdict))},
                  {"rule", f.rule}});
  }
  j["findings"] = fj;
  nlohmann::json collection;
  for (const auto& [name, info, path] :
       {std::tuple{"random", random_info, truth.samples_random},
        std::tuple{"primitives", primitive_info, truth.samples_primitives}}) {
    nlohmann::json c = {{"file", path.filename().string()}};
    if (info) {
      c["trials"] = info->trials;
      c["samples"] = info->samples;
      c["dropped_stances"] = info->dropped;
      c["failed_trials"] = info->failed_trials.size();
    }
    collection[name] = c;
  }
  j["collection"] = collection;
  nlohmann::json surfaces = nlohmann::json::array();
  for (const LearnedSurface& s : truth.surfaces) {
    nlohmann::json sj = {{"name", s.variant.name}, {"samples", s.samples}};
    if (s.surface) {
      const FitStatistics& st = s.surface->statistics();
      sj["file"] = fmt::format("surfaces/{}.json", s.variant.name);
      sj["points"] = st.points;
      sj["terms"] = st.terms;
      sj["rms_residual"] = st.rms_residual;
      sj["condition_number"] = st.condition_number;
      if (const auto& v = s.surface->validation()) {
        sj["validation"] = {{"folds", v->folds},
                            {"group_by", v->group_by},
                            {"n", v->n},
                            {"rmse", v->rmse},
                            {"r2", experiments_detail::numberOrNull(v->r2)},
                            {"spearman", experiments_detail::numberOrNull(v->spearman)}};
      } else {
        sj["validation_error"] = s.validation_error;
      }
    } else {
      sj["error"] = s.error;
    }
    surfaces.push_back(sj);
  }
  j["surfaces"] = surfaces;
  j["best_surface"] =
      best != nullptr ? nlohmann::json(best->variant.name) : nlohmann::json(nullptr);
  j["fig7"] = "fig7.json";
  if (sensor) j["fig7_sensor"] = "fig7-sensor.json";
  if (rocky) j["rocky"] = "rocky/rocky.json";
  if (gauntlet) j["gauntlet"] = "gauntlet/gauntlet.json";
  if (window.written) {
    j["fig6"] = {{"scores", "fig6-scores.csv"},
                 {"surface", window.surface},
                 {"nominal", {window.nominal.x(), window.nominal.y()}},
                 {"found", window.choice.found},
                 {"acceptable_cells", window.choice.acceptable_cells},
                 {"cells", window.cells}};
  }
  j["problems"] = result.problems;
  writeFileAtomically(out / "report.json", j.dump(2) + "\n");

  // ---- report.md ----
  std::ostringstream md;
  md << "# foothold: reproduction of Belter, Łabęcki, Skrzypczyński, ICRA 2010\n\n"
     << fmt::format(
            "*{} plan, seed {}, {} worker threads, foothold {}; wall time {} (collection {}, "
            "learning and Fig. 7 {}, Fig. 7 on the sensor map {}, rocky scenario {}, "
            "terrain-family benchmark {}, figures {}).*\n\n",
            plan.quick ? "Quick" : "Full", plan.evaluation.seed, resolveJobs(options.jobs),
            FOOTHOLD_VERSION, formatDuration(result.wall_time), formatDuration(stages.collection),
            formatDuration(stages.evaluation), formatDuration(stages.sensor),
            formatDuration(stages.rocky), formatDuration(stages.gauntlet),
            formatDuration(stages.figures))
     << "Every number below was measured by this run; the verdicts follow fixed rules (listed "
        "with each finding). Nothing is tuned towards the paper.\n\n";
  md << "## Findings\n\n| # | figure | the paper | foothold measured | verdict |\n"
        "|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < findings.size(); ++k) {
    const Finding& f = findings[k];
    md << fmt::format("| {} | {} | {} | {} | **{}** |\n", k + 1, f.figure, markdownEscape(f.paper),
                      markdownEscape(f.measured), toString(f.verdict));
  }
  // Each distinct rule once, with the findings it decides.
  md << "\nHow the verdicts are decided (fixed rules, findings.hpp):\n\n";
  std::vector<std::pair<std::string, std::string>> rules;  // rule, finding numbers
  for (std::size_t k = 0; k < findings.size(); ++k) {
    auto it = std::find_if(rules.begin(), rules.end(),
                           [&](const auto& r) { return r.first == findings[k].rule; });
    if (it == rules.end()) {
      rules.emplace_back(findings[k].rule, std::to_string(k + 1));
    } else {
      it->second += ", " + std::to_string(k + 1);
    }
  }
  for (const auto& [rule, numbers] : rules)
    md << fmt::format("- ({}) {}.\n", numbers, rule);
  md << "\n\n## Data collection\n\n| strategy | trials | samples | stances dropped | trials "
        "diverged | file |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, info, path] :
       {std::tuple{"random", random_info, truth.samples_random},
        std::tuple{"primitives", primitive_info, truth.samples_primitives}}) {
    if (info) {
      md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", name, info->trials, info->samples,
                        info->dropped, info->failed_trials.size(), path.filename().string());
    }
  }
  md << fmt::format(
      "\nrandom: {} walks of {:.2f} m over fresh rough terrains ({:.0f} cm peak to peak), every "
      "foot on a random reachable cell of its 15 × 15 window. primitives: {} kinds × {} heights × "
      "{} yaws × 2 tripods = {} configurations, {} trials, walks of {:.2f} m on flat ground with "
      "the primitive under one tripod's first footholds (docs/experiments.md).\n\n",
      plan.random.trialCount(), plan.random.random.distance,
      100.0 * plan.random.random.rough.amplitude, plan.primitives.primitives.kinds.size(),
      plan.primitives.primitives.heights.size(), plan.primitives.primitives.yaws_deg.size(),
      plan.primitives.primitives.configurationCount(), plan.primitives.trialCount(),
      plan.primitives.primitives.distance);
  md << fmt::format("## Learning (Figs. 4, 5)\n\n{} bins per axis, polynomial degree {}.\n\n",
                    plan.learning.bins.bins_per_axis, plan.learning.fit.degree)
     << "The held-out columns: the same learning cross-validated over 5 folds of whole "
        "trials, every stance predicted by a surface that did not see its trial (a negative "
        "r² predicts worse than the mean slip; docs/learning.md \"Validation\").\n\n"
     << "| surface | samples | training points | terms | rms residual | held-out rmse | "
        "held-out r² | held-out Spearman ρ | file |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const LearnedSurface& s : truth.surfaces) {
    if (s.surface) {
      const FitStatistics& st = s.surface->statistics();
      const auto& v = s.surface->validation();
      const std::string held_out =
          v ? fmt::format("{:.4f} | {:.3f} | {:.3f}", v->rmse, v->r2, v->spearman)
            : fmt::format("not validated: {} | | ", markdownEscape(s.validation_error));
      md << fmt::format("| {} | {} | {} | {} | {:.4f} | {} | surfaces/{}.json |\n", s.variant.name,
                        s.samples, st.points, st.terms, st.rms_residual, held_out, s.variant.name);
    } else {
      md << fmt::format("| {} | {} | not fitted: {} | | | | | | |\n", s.variant.name, s.samples,
                        markdownEscape(s.error));
    }
  }
  md << "\n"
     << image(out, "fig4.png", "Fig. 4, primitive data") << "\n"
     << image(out, "fig5.png", "Fig. 5, primitive data") << "\n"
     << image(out, "fig4-random.png", "Fig. 4, random-terrain data") << "\n"
     << image(out, "fig5-random.png", "Fig. 5, random-terrain data") << "\n";
  md << "## Fig. 6\n\n";
  if (window.written) {
    md << fmt::format(
              "The window around the roughest nominal foothold of the left front leg along the "
              "first "
              "evaluation terrain's path, at ({:.3f}, {:.3f}) m, assessed by {} (k = {}; "
              "reachability "
              "is not tested here, the walks test it): {} of {} cells acceptable, {}.\n\n",
              window.nominal.x(), window.nominal.y(), window.surface, plan.evaluation.selector.k,
              window.choice.acceptable_cells, window.cells,
              window.choice.found
                  ? fmt::format("chosen cell ({}, {}) with Q = {:.4f}", window.choice.cell.row,
                                window.choice.cell.col, window.choice.q)
                  : std::string("none chosen"))
       << image(out, "fig6.png", "Fig. 6") << "\n";
  } else {
    md << "Not produced (no learned surface).\n\n";
  }
  md << fmt::format(
            "## Fig. 7\n\n{} runs per condition, each a straight walk of {:.2f} m; run r walks "
            "rough terrain r ({:.0f} cm peak to peak) with walk seed r in every condition; the "
            "planners read the true terrain. Accumulated slippage = Σ r over the run's stances "
            "(std: sample standard deviation over runs).\n\n",
            plan.evaluation.runs, plan.evaluation.distance, 100.0 * plan.evaluation.rough.amplitude)
     << fig7Table(fig7_result) << "\n"
     << image(out, "fig7.png", "Fig. 7") << "\n";
  if (sensor) {
    md << fmt::format(
              "### On the sensor's map\n\nThe same runs with every planner reading the CAS "
              "elevation map the simulated structured-light sensor builds during the walk, "
              "started with the frames of a {:.2f} m approach to the start pose "
              "(docs/mapping.md, \"Starting on the sensor map\").\n\n",
              kDefaultApproachScan)
       << fig7Table(sensor->evaluation) << "\n"
       << image(out, "fig7-sensor.png", "Fig. 7 on the sensor map") << "\n";
  }
  md << "## Figs. 8–10: the rocky terrain\n\n";
  if (rocky) {
    md << fmt::format(
              "Path \"{}\" on the rocky map of seed {}, both runs with walk seed {}; the learned "
              "run uses {}.\n\n",
              plan.rocky.path, plan.rocky.terrain_seed, rocky->nominal.result.seed,
              rocky->surface_name)
       << "| run | end | final heading | heading error | largest orientation error | highest "
          "foothold | distance | mean slip | steps not achievable |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, run] : {std::pair{"without selection (nominal)", &rocky->nominal},
                                    std::pair{"with selection (learned)", &rocky->learned}}) {
      const WalkResult& r = run->result;
      md << fmt::format(
          "| {} | {} | {:.1f}° | {:+.1f}° | {:.1f}° | {:.1f} cm | {:.2f} m | {} | {} |\n", name,
          r.fell ? fmt::format("fell at {:.1f} s", r.fall_time)
                 : (r.completed ? std::string("completed") : std::string(toString(r.status))),
          r.final_heading * kRadToDeg, r.heading_error * kRadToDeg,
          r.max_orientation_error * kRadToDeg, 100.0 * run->highest_foothold, r.distance,
          fixed(r.mean_slip, 4), r.steps_not_achievable);
    }
    md << "\n"
       << image(out, "fig8.png", "Fig. 8") << "\n"
       << image(out, "fig9.png", "Fig. 9") << "\n"
       << image(out, "fig10.png", "Fig. 10") << "\n";
    if (options.render_walk) {
      md << "The end of both walks in 3-D (`foothold render`; orange trunk, blue legs, magenta "
            "trunk path, yellow slip arrows, the last foothold-search windows coloured by Q "
            "with the chosen cell in white):\n\n"
         << image(out, "rocky-nominal-3d.png", "rocky scene, without selection, 3-D") << "\n"
         << image(out, "rocky-learned-3d.png", "rocky scene, with selection, 3-D") << "\n";
    }
  } else {
    md << (rocky_error.empty() ? std::string("Not run (no learned surface).\n\n")
                               : fmt::format("No result: the simulation diverged ({}).\n\n",
                                             markdownEscape(rocky_error)));
  }
  if (gauntlet) {
    md << fmt::format(
              "## The terrain-family benchmark (not in the paper)\n\n{} walks per family and "
              "planner over seeded scenes of {} terrain families (stepping stones, rubble, "
              "blocks, pits, slopes, stairs, the paper's rough and rocky grounds and a mix; "
              "docs/gauntlet.md), every planner on the same scenes with the same noise; the "
              "learned planner uses {}. Falls are counted by cause; details, pictures of each "
              "family and every walk in gauntlet/ (report.md, walks.csv).\n\n",
              gauntlet->walks, gauntlet->families.size(),
              best != nullptr ? best->variant.name : std::string("no surface (none fitted)"))
       << image(out, "gauntlet/gauntlet.png", "terrain-family benchmark") << "\n"
       << gauntletTableMarkdown(*gauntlet) << "\n";
  }
  md << "## Problems\n\n";
  if (result.problems.empty()) md << "None.\n";
  for (const std::string& p : result.problems)
    md << "- " << markdownEscape(p) << "\n";
  md << "\n## Files\n\nsamples-random.csv, samples-primitives.csv (+ .json sidecars): the "
        "samples; surfaces/*.json: the four decision surfaces; fig7.csv, fig7.json (every run), "
        "fig7-sensor.*: Fig. 7; fig6-scores.csv: the Fig. 6 window; rocky/: the two walks "
        "(trajectory.csv, stances.csv, summary.json), the map and rocky.json; gauntlet/: the "
        "terrain-family benchmark (gauntlet.csv, walks.csv, gauntlet.json, report.md, "
        "figures); report.json: this report as data.\n";
  result.report = out / "report.md";
  writeFileAtomically(result.report, md.str());
  say(options.log, fmt::format("report: {}", result.report.string()));
  return result;
}

}  // namespace foothold
