#include "foothold/experiments/gauntlet.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "foothold/control/walk_path.hpp"
#include "foothold/core/angles.hpp"
#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/first_repeat.hpp"
#include "foothold/experiments/fig7_evaluation.hpp"
#include "foothold/experiments/fig7_pipeline.hpp"
#include "foothold/experiments/gauntlet_comparison.hpp"
#include "foothold/grid/map_io.hpp"
#include "foothold/harness/experiment_seeds.hpp"
#include "foothold/harness/parallel_trials.hpp"
#include "foothold/harness/record_journal.hpp"
#include "foothold/harness/result_json.hpp"
#include "foothold/sim/hexapod_simulation.hpp"
#include "gauntlet_journal.hpp"

namespace foothold {
namespace {

using result_json::fallCauseJson;
using result_json::numberOrNull;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t causeIndex(FallCauseKind kind) {
  for (std::size_t k = 0; k < kFallCauses.size(); ++k) {
    if (kFallCauses[k] == kind) return k;
  }
  return kFallCauses.size();
}

GauntletWalk runOneWalk(const GauntletOptions& o, const FamilyScene& scene,
                        const GauntletPlanner& planner, int index) {
  GauntletWalk w;
  w.family = scene.family;
  w.planner = planner.name;
  w.index = index;
  w.scene_seed = scene.seed;
  w.walk_seed = deriveSeed(o.seed, SeedStream::kGauntletRun, static_cast<std::uint64_t>(index));
  WalkSetup setup;
  setup.model = o.model;
  setup.terrain = scene.heights;
  setup.gait = o.gait;
  setup.sim = o.sim;
  setup.path = parseWalkPath(scene.path);
  setup.planner = planner.spec;
  setup.map_source = o.map_source;
  setup.start = scene.start;
  setup.seed = w.walk_seed;
  setup.record_trajectory = false;
  try {
    const WalkResult r = runWalk(setup);
    w.completed = r.completed;
    w.fell = r.fell;
    w.fall_cause = r.fall_cause;
    w.mean_slip = r.mean_slip;
    w.slip_samples = r.slip_samples;
    w.heading_error = r.heading_error;
    w.distance = r.distance;
    w.steps_not_achievable = r.steps_not_achievable;
    w.sim_time = r.sim_time;
    w.wall_time = r.wall_time;
  } catch (const StartPoseError& e) {
    w.start_failed = true;
    w.error = e.what();
  } catch (const SimulationError& e) {
    w.diverged = true;
    w.error = e.what();
  }
  return w;
}

}  // namespace

int gauntletWalks(bool quick) noexcept {
  return quick ? 3 : 10;
}

void GauntletOptions::validate() const {
  if (families.empty()) throw InputError("gauntlet: no terrain family chosen");
  if (planners.empty()) throw InputError("gauntlet: no planner chosen");
  if (walks < 1 || walks > 100000) {
    throw InputError("gauntlet: walks per family and planner must be in [1, 100000], got " +
                     std::to_string(walks));
  }
  if (jobs < 0) throw InputError("gauntlet: jobs must be >= 0 (0 = one per core)");
  for (const GauntletPlanner& p : planners) {
    if (p.name.empty()) throw InputError("gauntlet: a planner has no name");
    if (p.spec.kind == PlannerSpec::Kind::kLearned && !p.spec.surface && !p.spec.model) {
      throw InputError("gauntlet: planner " + p.name + " needs a decision surface or a model");
    }
  }
  const RepeatedItem planner = firstRepeat(
      planners,
      [](const GauntletPlanner& a, const GauntletPlanner& b) { return a.name == b.name; });
  if (planner.again < planners.size()) {
    throw InputError("gauntlet: planner " + planners[planner.again].name + " is listed twice");
  }
  if (const RepeatedItem family = firstRepeat(families); family.again < families.size()) {
    throw InputError("gauntlet: family " + std::string(toString(families[family.again])) +
                     " is listed twice");
  }
  gait.validate();
  sim.validate();
}

const GauntletCell* GauntletResult::find(TerrainFamily family,
                                         std::string_view planner) const noexcept {
  for (const GauntletCell& c : cells) {
    if (c.family == family && c.planner == planner) return &c;
  }
  return nullptr;
}

GauntletCell summariseGauntletCell(TerrainFamily family, const std::string& planner,
                                   const std::vector<GauntletWalk>& walks) {
  GauntletCell c;
  c.family = family;
  c.planner = planner;
  double sum = 0.0, sum_sq = 0.0, heading = 0.0;
  int slips = 0, headings = 0;
  for (const GauntletWalk& w : walks) {
    if (w.family != family || w.planner != planner) continue;
    ++c.runs;
    if (w.start_failed) {
      ++c.start_failures;
      continue;
    }
    if (w.diverged) {
      ++c.diverged;
      continue;
    }
    c.steps_not_achievable += w.steps_not_achievable;
    if (w.fell) {
      ++c.falls;
      const std::size_t k = causeIndex(w.fall_cause.kind);
      if (k < c.falls_by_cause.size()) ++c.falls_by_cause[k];
    } else {
      heading += std::abs(w.heading_error) * kDegreesPerRadian;
      ++headings;
    }
    if (std::isfinite(w.mean_slip)) {
      sum += w.mean_slip;
      sum_sq += w.mean_slip * w.mean_slip;
      ++slips;
    }
  }
  if (slips > 0) c.mean_slip = sum / slips;
  if (slips > 1) {
    c.std_slip =
        std::sqrt(std::max(0.0, (sum_sq - slips * c.mean_slip * c.mean_slip) / (slips - 1)));
  }
  if (headings > 0) c.mean_abs_heading_error_deg = heading / headings;
  return c;
}

GauntletWalkCost gauntletWalkCost(const std::vector<GauntletWalk>& walks, TerrainFamily family,
                                  std::string_view planner, double failure_cost) {
  GauntletWalkCost c;
  double sum = 0.0;
  for (const GauntletWalk& w : walks) {
    if (w.family != family || w.planner != planner) continue;
    const bool failed = w.fell || w.start_failed || w.diverged || !std::isfinite(w.mean_slip);
    sum += failed ? failure_cost : w.mean_slip;
    c.failures += failed ? 1 : 0;
    ++c.walks;
  }
  if (c.walks > 0) c.mean_cost = sum / c.walks;
  return c;
}

GauntletResult runGauntlet(const GauntletOptions& o) {
  o.validate();
  const auto start = std::chrono::steady_clock::now();
  const std::size_t nf = o.families.size(), np = o.planners.size();
  const auto nw = static_cast<std::size_t>(o.walks);

  // The scenes, shared by every planner (generated in parallel too).
  std::vector<FamilyScene> scenes(nf * nw);
  std::vector<std::size_t> scene_items(scenes.size());
  for (std::size_t k = 0; k < scene_items.size(); ++k)
    scene_items[k] = k;
  ParallelOptions parallel;
  parallel.jobs = o.jobs;
  parallel.stop_requested = o.stop_requested;
  forEachTrial(scene_items, parallel, [&](std::size_t k) {
    const std::size_t f = k / nw, i = k % nw;
    scenes[k] =
        generateFamilyScene(o.families[f], deriveSeed(o.seed, SeedStream::kGauntletTerrain, i));
  });

  GauntletResult result;
  result.families = o.families;
  for (const GauntletPlanner& p : o.planners)
    result.planners.push_back(p.name);
  result.walks = o.walks;
  result.seed = o.seed;
  result.map_source = o.map_source;
  result.runs.resize(nf * np * nw);
  JournalPlan plan;
  plan.path = o.journal;
  plan.resume = o.resume;
  plan.identity = gauntlet_journal::identity(o);
  plan.items = result.runs.size();
  plan.what = "benchmark";
  plan.how_to_continue = "continue it with --resume";
  JournaledRun<GauntletWalk> journal(plan, gauntlet_journal::walkFromJson,
                                     gauntlet_journal::walkJson);
  const std::map<std::size_t, GauntletWalk>& journaled = journal.kept();
  std::vector<std::size_t> items;
  for (std::size_t k = 0; k < result.runs.size(); ++k) {
    const auto found = journaled.find(k);
    if (found != journaled.end()) {
      result.runs[k] = found->second;
    } else {
      items.push_back(k);
    }
  }
  std::mutex mutex;
  std::size_t done = journaled.size();
  if (o.progress && done > 0) o.progress(done, result.runs.size());
  const std::size_t completed = forEachTrial(items, parallel, [&](std::size_t k) {
    const std::size_t f = k / (np * nw), p = (k / nw) % np, i = k % nw;
    GauntletWalk w = runOneWalk(o, scenes[f * nw + i], o.planners[p], static_cast<int>(i));
    journal.append(k, w);
    const std::lock_guard lock(mutex);
    result.runs[k] = std::move(w);
    ++done;
    if (o.progress) o.progress(done, result.runs.size());
  });
  if (completed < items.size()) {
    throw InputError("gauntlet: stopped after " + std::to_string(journaled.size() + completed) +
                     " of " + std::to_string(result.runs.size()) + " walks; " +
                     (o.journal.empty() ? std::string("nothing was written")
                                        : "no results written; the finished walks are kept in " +
                                              o.journal.string() + " for --resume"));
  }
  for (TerrainFamily f : o.families) {
    for (const GauntletPlanner& p : o.planners)
      result.cells.push_back(summariseGauntletCell(f, p.name, result.runs));
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void writeGauntlet(const GauntletResult& r, const std::filesystem::path& dir) {
  writeFileAtomically(dir / "gauntlet.csv", [&](std::ostream& out) {
    out << "family,planner,runs,falls,mean_slip,std_slip,mean_abs_heading_error_deg,"
           "steps_not_achievable,start_failures";
    for (FallCauseKind k : kFallCauses)
      out << ",falls_" << toString(k);
    out << ",diverged\n";
    for (const GauntletCell& c : r.cells) {
      out << toString(c.family) << ',' << c.planner << ',' << c.runs << ',' << c.falls << ','
          << formatNumber(c.mean_slip) << ',' << formatNumber(c.std_slip) << ','
          << formatNumber(c.mean_abs_heading_error_deg) << ',' << c.steps_not_achievable << ','
          << c.start_failures;
      for (int n : c.falls_by_cause)
        out << ',' << n;
      out << ',' << c.diverged << '\n';
    }
  });
  const GauntletComparisons comparisons = compareGauntletPlanners(r, kGauntletReferencePlanner);
  if (!comparisons.means.empty()) writeGauntletComparisons(comparisons, dir / "comparison.csv");
  writeFileAtomically(dir / "walks.csv", [&](std::ostream& out) {
    out << "family,planner,walk,scene_seed,walk_seed,outcome,fall_cause,fall_leg,fall_time,"
           "mean_slip,slip_samples,heading_error_deg,distance,steps_not_achievable,sim_time,"
           "wall_time\n";
    for (const GauntletWalk& w : r.runs) {
      const char* outcome = w.start_failed ? "start_failed"
                            : w.diverged   ? "diverged"
                            : w.fell       ? "fell"
                            : w.completed  ? "completed"
                                           : "stopped";
      out << toString(w.family) << ',' << w.planner << ',' << w.index << ',' << w.scene_seed << ','
          << w.walk_seed << ',' << outcome << ',' << toString(w.fall_cause.kind) << ','
          << (w.fall_cause.leg >= 0 ? std::string(legName(w.fall_cause.leg)) : std::string()) << ','
          << formatNumber(w.fell ? w.fall_cause.time : kNaN) << ',' << formatNumber(w.mean_slip)
          << ',' << w.slip_samples << ',' << formatNumber(w.heading_error * kDegreesPerRadian)
          << ',' << formatNumber(w.distance) << ',' << w.steps_not_achievable << ','
          << formatNumber(w.sim_time) << ',' << formatNumber(w.wall_time) << '\n';
    }
  });
  nlohmann::json j;
  j["protocol"] = {{"seed", r.seed},
                   {"walks", r.walks},
                   {"map_source", std::string(toString(r.map_source))},
                   {"planners", r.planners}};
  nlohmann::json families = nlohmann::json::array();
  for (TerrainFamily f : r.families)
    families.push_back(std::string(toString(f)));
  j["protocol"]["families"] = std::move(families);
  j["wall_time_s"] = r.wall_time;
  nlohmann::json cells = nlohmann::json::array();
  for (const GauntletCell& c : r.cells) {
    nlohmann::json cj = {{"family", std::string(toString(c.family))},
                         {"planner", c.planner},
                         {"runs", c.runs},
                         {"falls", c.falls},
                         {"start_failures", c.start_failures},
                         {"diverged", c.diverged},
                         {"mean_slip", numberOrNull(c.mean_slip)},
                         {"std_slip", numberOrNull(c.std_slip)},
                         {"mean_abs_heading_error_deg", numberOrNull(c.mean_abs_heading_error_deg)},
                         {"steps_not_achievable", c.steps_not_achievable}};
    for (std::size_t k = 0; k < kFallCauses.size(); ++k)
      cj["falls_by_cause"][std::string(toString(kFallCauses[k]))] = c.falls_by_cause[k];
    cells.push_back(std::move(cj));
  }
  j["cells"] = std::move(cells);
  nlohmann::json walks = nlohmann::json::array();
  for (const GauntletWalk& w : r.runs) {
    nlohmann::json wj = {{"family", std::string(toString(w.family))},
                         {"planner", w.planner},
                         {"walk", w.index},
                         {"scene_seed", w.scene_seed},
                         {"walk_seed", w.walk_seed},
                         {"completed", w.completed},
                         {"fell", w.fell},
                         {"start_failed", w.start_failed},
                         {"diverged", w.diverged},
                         {"mean_slip", numberOrNull(w.mean_slip)}};
    if (w.fell) {
      wj["fall_cause"] = fallCauseJson(w.fall_cause);
    }
    if (!w.error.empty()) wj["error"] = w.error;
    walks.push_back(std::move(wj));
  }
  j["walks"] = std::move(walks);
  writeFileAtomically(dir / "gauntlet.json", j.dump(2) + "\n");
}

std::shared_ptr<const DecisionSurface> learnBenchmarkSurface(const std::filesystem::path& dir,
                                                             std::uint64_t seed, int jobs,
                                                             std::ostream* progress,
                                                             const std::atomic<bool>* stop) {
  std::filesystem::create_directories(dir);
  CollectionProtocol protocol = defaultCollectionProtocol(CollectionStrategy::kPrimitives, true);
  protocol.seed = seed;
  const std::filesystem::path samples = dir / "samples-primitives.csv";
  (void)collectOrReuse(protocol, samples, jobs, progress, stop);
  const SurfaceVariant variant{"primitives-K1K2K3",
                               CollectionStrategy::kPrimitives,
                               {CoefficientId::kK1, CoefficientId::kK2, CoefficientId::kK3}};
  const LearnedSurface learned = learnSurface(variant, loadSampleSet(samples, variant.inputs));
  if (!learned.surface) {
    throw InputError("gauntlet: the learned planner's surface could not be fitted: " +
                     learned.error);
  }
  learned.surface->save(dir / (variant.name + ".json"));
  return learned.surface;
}

std::string gauntletTableMarkdown(const GauntletResult& r) {
  std::ostringstream out;
  out << "| family | planner | runs | falls | start failures | mean slip | std slip | "
         "mean abs heading error [deg] | steps not achievable | falls by cause |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  auto fixed = [](double v, int digits) {
    if (!std::isfinite(v)) return std::string("–");
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
    return std::string(buffer);
  };
  for (const GauntletCell& c : r.cells) {
    std::string causes;
    for (std::size_t k = 0; k < kFallCauses.size(); ++k) {
      if (c.falls_by_cause[k] == 0) continue;
      if (!causes.empty()) causes += ", ";
      causes += std::string(toString(kFallCauses[k])) + " " + std::to_string(c.falls_by_cause[k]);
    }
    if (c.diverged > 0) {
      if (!causes.empty()) causes += ", ";
      causes += "diverged " + std::to_string(c.diverged);
    }
    out << "| " << toString(c.family) << " | " << c.planner << " | " << c.runs << " | " << c.falls
        << " | " << c.start_failures << " | " << fixed(c.mean_slip, 3) << " | "
        << fixed(c.std_slip, 3) << " | " << fixed(c.mean_abs_heading_error_deg, 1) << " | "
        << c.steps_not_achievable << " | " << (causes.empty() ? "–" : causes) << " |\n";
  }
  return out.str();
}

std::vector<std::string> writeGauntletReport(const GauntletResult& r,
                                             const std::filesystem::path& dir,
                                             const std::optional<PlotTool>& plots) {
  std::vector<std::string> problems;
  std::vector<std::pair<TerrainFamily, bool>> pictures;
  std::filesystem::create_directories(dir / "terrains");
  for (TerrainFamily f : r.families) {
    const FamilyScene scene =
        generateFamilyScene(f, deriveSeed(r.seed, SeedStream::kGauntletTerrain, 0));
    const std::string name(toString(f));
    const std::filesystem::path csv = dir / "terrains" / (name + ".csv");
    saveHeightGrid(scene.heights, csv);
    bool drawn = false;
    if (plots) {
      const std::string problem =
          runPlot(*plots, {"terrain", "--terrain", csv.string(), "--start",
                           std::to_string(scene.start.x()) + "," + std::to_string(scene.start.y()),
                           "--title", name + " (scene 0: " + scene.path + ")", "--out",
                           (dir / ("terrain-" + name + ".png")).string()});
      if (problem.empty()) {
        drawn = true;
      } else {
        problems.push_back("terrain-" + name + ".png: " + problem);
      }
    }
    pictures.emplace_back(f, drawn);
  }
  bool bars = false;
  if (plots) {
    const std::string problem =
        runPlot(*plots, {"gauntlet", "--csv", (dir / "gauntlet.csv").string(), "--out",
                         (dir / "gauntlet.png").string()});
    if (problem.empty()) {
      bars = true;
    } else {
      problems.push_back("gauntlet.png: " + problem);
    }
  }
  std::ostringstream md;
  md << "# Terrain-family benchmark\n\n"
     << r.walks << " walks per family and planner, seed " << r.seed << ", planners reading the "
     << (r.map_source == MapSource::kTruth ? "true terrain" : "sensor's map") << "; "
     << r.runs.size() << " walks in " << std::llround(r.wall_time)
     << " s. Every planner walks the same scenes with the same noise. A walk that cannot "
        "stand up at its start counts as a start failure; a fall is counted by its cause "
        "(docs/gauntlet.md).\n\n";
  if (bars) md << "![mean slip and falls per family](gauntlet.png)\n\n";
  md << gauntletTableMarkdown(r) << '\n';
  const std::string comparison =
      gauntletComparisonMarkdown(compareGauntletPlanners(r, kGauntletReferencePlanner));
  if (!comparison.empty()) md << comparison << '\n';
  md << "## The families (scene 0 of each)\n\n";
  for (const auto& [f, drawn] : pictures) {
    const FamilyScene scene =
        generateFamilyScene(f, deriveSeed(r.seed, SeedStream::kGauntletTerrain, 0));
    md << "### " << toString(f) << "\n\npath `" << scene.path << "`; drawn parameters:";
    for (const FamilyParameter& p : scene.parameters)
      md << ' ' << p.name << " = " << formatNumber(p.value) << ';';
    md << "\n\n";
    if (drawn) md << "![" << toString(f) << "](terrain-" << toString(f) << ".png)\n\n";
  }
  if (!problems.empty()) {
    md << "## Figures not drawn\n\n";
    for (const std::string& p : problems)
      md << "- " << p << '\n';
  }
  writeFileAtomically(dir / "report.md", md.str());
  return problems;
}

}  // namespace foothold
