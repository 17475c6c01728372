// report.json and report.md of a reproduction: every measured number beside
// the paper's findings, the collections, the surfaces with their held-out
// validation, the figures and the problems met.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <tuple>
#include <vector>

#include "foothold/core/angles.hpp"
#include "foothold/core/atomic_file.hpp"
#include "foothold/core/error.hpp"
#include "foothold/experiments/gauntlet_comparison.hpp"
#include "foothold/harness/parallel_trials.hpp"
#include "foothold/harness/progress_line.hpp"
#include "foothold/harness/result_json.hpp"
#include "foothold/harness/sample_files.hpp"
#include "foothold/mapping/elevation_map.hpp"
#include "reproduction_run.hpp"

#ifndef FOOTHOLD_VERSION
#define FOOTHOLD_VERSION "unknown"
#endif

namespace foothold::experiments_detail {
namespace {

std::string fixed(double v, int digits = 3) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}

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

/// One collection's sample file and what its sidecar says (none when unreadable).
struct CollectionFile {
  const char* name;
  std::optional<SampleFileInfo> info;
  std::filesystem::path path;
};

std::vector<CollectionFile> collectionFiles(const Fig7PipelineResult& truth) {
  const auto sidecar = [](const std::filesystem::path& p) {
    try {
      return std::optional<SampleFileInfo>(readSampleSidecar(p));
    } catch (const InputError&) {
      return std::optional<SampleFileInfo>();
    }
  };
  return {{"random", sidecar(truth.samples_random), truth.samples_random},
          {"primitives", sidecar(truth.samples_primitives), truth.samples_primitives}};
}

nlohmann::json reportJson(const ReproductionRun& run, const std::vector<Finding>& findings,
                          const std::vector<CollectionFile>& collections) {
  const ReproductionPlan& plan = run.plan();
  const Fig7PipelineResult& truth = run.truth;
  const std::optional<Fig7PipelineResult>& sensor = run.sensor;
  const std::optional<RockyScenarioResult>& rocky = run.rocky;
  const std::optional<GauntletResult>& gauntlet = run.gauntlet;
  const LearnedSurface* best = run.best();
  const WindowFigure& window = run.window;
  const StageTimes& stages = run.stages;
  const ReproduceOptions& options = run.options;
  nlohmann::json j;
  j["foothold_version"] = FOOTHOLD_VERSION;
  j["plan"] = plan.quick ? "quick" : "full";
  j["seed"] = plan.evaluation.seed;
  j["jobs"] = resolveJobs(options.jobs);
  j["wall_time_s"] = run.wall_time;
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
  for (const auto& [name, info, path] : collections) {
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
                            {"r2", result_json::numberOrNull(v->r2)},
                            {"spearman", result_json::numberOrNull(v->spearman)}};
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
  if (!run.learning_curves.empty()) j["learning_curve"] = "learning-curve.csv";
  if (run.shipped_model) {
    nlohmann::json model = {{"file", run.shipped_model_path.string()},
                            {"options", describe(run.shipped_model->options())}};
    if (const auto& v = run.shipped_model->validation()) {
      model["validation"] = {{"folds", v->folds},
                             {"group_by", v->group_by},
                             {"n", v->quality.n},
                             {"rmse", v->quality.rmse},
                             {"r2", result_json::numberOrNull(v->quality.r2)},
                             {"spearman", result_json::numberOrNull(v->quality.spearman)}};
    }
    j["shipped_model"] = model;
  }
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
  j["problems"] = run.problems;
  return j;
}

void markdownFindings(std::ostream& md, const ReproductionRun& run,
                      const std::vector<Finding>& findings) {
  const ReproductionPlan& plan = run.plan();
  const StageTimes& stages = run.stages;
  const ReproduceOptions& options = run.options;
  md << "# foothold: reproduction of Belter, Łabęcki, Skrzypczyński, ICRA 2010\n\n"
     << fmt::format(
            "*{} plan, seed {}, {} worker threads, foothold {}; wall time {} (collection {}, "
            "learning and Fig. 7 {}, Fig. 7 on the sensor map {}, rocky scenario {}, "
            "terrain-family benchmark {}, figures {}).*\n\n",
            plan.quick ? "Quick" : "Full", plan.evaluation.seed, resolveJobs(options.jobs),
            FOOTHOLD_VERSION, formatDuration(run.wall_time), formatDuration(stages.collection),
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
}

// The shipped descriptor model the benchmark walks with: its own record of
// how it was trained and validated (its file's provenance and validation).
void markdownShippedModel(std::ostream& md, const ReproductionRun& run) {
  if (!run.shipped_model) return;
  const SlipModel& m = *run.shipped_model;
  const SlipModelProvenance& p = m.provenance();
  md << fmt::format(
      "\n**The shipped descriptor model** (`{}`, the benchmark's `learned-model`): {} over {} "
      "inputs, trained by `{}` on {} stances of {} trials (data {}). ",
      run.shipped_model_path.filename().string(), describe(m.options()), m.inputNames().size(),
      p.command, p.samples, p.groups, p.data_digest);
  if (const auto& v = m.validation()) {
    md << fmt::format(
        "Held-out over {} folds of whole `{}` groups, one of {} candidates validated: rmse {:.4f}, "
        "r² "
        "{:.3f}, Spearman ρ {:.3f} (n = {}).\n",
        v->folds, v->group_by, v->candidates, v->quality.rmse, v->quality.r2, v->quality.spearman,
        v->quality.n);
  } else {
    md << "Its file holds no validation.\n";
  }
  if (const auto& k = m.selection()) {
    const auto best = static_cast<std::size_t>(
        std::find(k->candidates.begin(), k->candidates.end(), k->k) - k->candidates.begin());
    md << fmt::format(
        "It walks with k = {} (the weight of K4 in Q), chosen in training among k = {} by {} "
        "walks per candidate over every family: geometric mean cost per walk {:.4f} (its mean slip "
        "per stance, the failure slip for a fall).\n",
        k->k, fmt::join(k->candidates, ", "), k->walks, k->scores[best]);
  }
}

// Held-out r² against the number of training trials, one row per surface.
void markdownLearningCurves(std::ostream& md, const ReproductionRun& run) {
  if (run.learning_curves.empty()) return;
  md << "\n**Learning curves.** The same validation on random draws of fewer trials "
        "(`learning-curve.csv`): a curve still rising at the full data asks for more trials, a "
        "flat one for inputs that explain more of the slip.\n\n"
     << "| surface | held-out r² by training trials |\n|---|---|\n";
  for (const SurfaceLearningCurve& curve : run.learning_curves) {
    std::string cells;
    for (const LearningCurvePoint& p : curve.points) {
      if (!cells.empty()) cells += ", ";
      cells += p.error.empty() ? fmt::format("{}: {:.3f}", p.groups, p.quality.r2)
                               : fmt::format("{}: not validated", p.groups);
    }
    md << fmt::format("| {} | {} |\n", curve.surface, cells.empty() ? "too few trials" : cells);
  }
  md << "\n" << image(run.options.out, "learning-curve.png", "learning curves") << "\n";
}

void markdownLearning(std::ostream& md, const ReproductionRun& run,
                      const std::vector<CollectionFile>& collections) {
  const ReproductionPlan& plan = run.plan();
  const std::filesystem::path& out = run.options.out;
  const Fig7PipelineResult& truth = run.truth;
  md << "\n\n## Data collection\n\n| strategy | trials | samples | stances dropped | trials "
        "diverged | file |\n|---|---|---|---|---|---|\n";
  for (const auto& [name, info, path] : collections) {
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
  markdownLearningCurves(md, run);
  markdownShippedModel(md, run);
  md << "\n"
     << image(out, "fig4.png", "Fig. 4, primitive data") << "\n"
     << image(out, "fig5.png", "Fig. 5, primitive data") << "\n"
     << image(out, "fig4-random.png", "Fig. 4, random-terrain data") << "\n"
     << image(out, "fig5-random.png", "Fig. 5, random-terrain data") << "\n";
}

void markdownFig6And7(std::ostream& md, const ReproductionRun& run) {
  const ReproductionPlan& plan = run.plan();
  const std::filesystem::path& out = run.options.out;
  const EvaluationResult& fig7_result = run.truth.evaluation;
  const std::optional<Fig7PipelineResult>& sensor = run.sensor;
  const WindowFigure& window = run.window;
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
              "(docs/mapping.md, \"Starting on the sensor map\"); the decision surfaces compute "
              "K1..K4 from its heights smoothed by `coefficient_smoothing: {}` (docs/mapping.md, "
              "\"Smoothing the heights of K1..K4\").\n\n",
              kDefaultApproachScan,
              coefficientSmoothingName(ElevationMapParams{}.coefficient_smoothing))
       << fig7Table(sensor->evaluation) << "\n"
       << image(out, "fig7-sensor.png", "Fig. 7 on the sensor map") << "\n";
  }
}

void markdownRocky(std::ostream& md, const ReproductionRun& run) {
  const ReproductionPlan& plan = run.plan();
  const std::filesystem::path& out = run.options.out;
  const std::optional<RockyScenarioResult>& rocky = run.rocky;
  const std::string& rocky_error = run.rocky_error;
  const ReproduceOptions& options = run.options;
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
          r.final_heading * kDegreesPerRadian, r.heading_error * kDegreesPerRadian,
          r.max_orientation_error * kDegreesPerRadian, 100.0 * run->highest_foothold, r.distance,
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
}

void markdownBenchmarkAndFiles(std::ostream& md, const ReproductionRun& run) {
  const std::filesystem::path& out = run.options.out;
  const std::optional<GauntletResult>& gauntlet = run.gauntlet;
  const LearnedSurface* best = run.best();
  if (gauntlet) {
    md << fmt::format(
              "## The terrain-family benchmark (not in the paper)\n\n{} walks per family and "
              "planner over seeded scenes of {} terrain families (stepping stones, rubble, "
              "blocks, pits, slopes, stairs, the paper's rough and rocky grounds and a mix; "
              "docs/gauntlet.md), every planner on the same scenes with the same noise; "
              "`learned` uses the best surface, {}, and `learned-model` the shipped descriptor "
              "model, {} (what `--planner learned` loads; docs/learning.md). Falls are counted by "
              "cause; details, pictures of each family and every walk in gauntlet/ (report.md, "
              "walks.csv).\n\n",
              gauntlet->walks, gauntlet->families.size(),
              best != nullptr ? best->variant.name : std::string("no surface (none fitted)"),
              run.shipped_model ? fmt::format("`{}`", run.shipped_model_path.filename().string())
                                : std::string("not found (see Problems)"))
       << image(out, "gauntlet/gauntlet.png", "terrain-family benchmark") << "\n"
       << gauntletTableMarkdown(*gauntlet) << "\n"
       << gauntletComparisonMarkdown(compareGauntletPlanners(*gauntlet, kGauntletReferencePlanner),
                                     3);
  }
  md << "## Problems\n\n";
  if (run.problems.empty()) md << "None.\n";
  for (const std::string& p : run.problems)
    md << "- " << markdownEscape(p) << "\n";
  md << "\n## Files\n\nsamples-random.csv, samples-primitives.csv (+ .json sidecars): the "
        "samples; surfaces/*.json: the four decision surfaces; fig7.csv, fig7.json (every run), "
        "fig7-sensor.*: Fig. 7; fig6-scores.csv: the Fig. 6 window; rocky/: the two walks "
        "(trajectory.csv, stances.csv, summary.json), the map and rocky.json; gauntlet/: the "
        "terrain-family benchmark (gauntlet.csv, walks.csv, gauntlet.json, report.md, "
        "figures); report.json: this report as data.\n";
}

}  // namespace

std::filesystem::path writeReproductionReport(const ReproductionRun& run,
                                              const std::vector<Finding>& findings) {
  const std::vector<CollectionFile> collections = collectionFiles(run.truth);
  writeFileAtomically(run.options.out / "report.json",
                      reportJson(run, findings, collections).dump(2) + "\n");
  std::ostringstream md;
  markdownFindings(md, run, findings);
  markdownLearning(md, run, collections);
  markdownFig6And7(md, run);
  markdownRocky(md, run);
  markdownBenchmarkAndFiles(md, run);
  const std::filesystem::path report = run.options.out / "report.md";
  writeFileAtomically(report, md.str());
  return report;
}

}  // namespace foothold::experiments_detail
