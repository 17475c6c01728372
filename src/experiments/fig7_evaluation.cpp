#include "foothold/experiments/fig7_evaluation.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string_view>

#include "foothold/core/angles.hpp"
#include "foothold/core/atomic_file.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/fnv1a.hpp"
#include "foothold/harness/experiment_seeds.hpp"
#include "foothold/harness/json_integers.hpp"
#include "foothold/harness/parallel_trials.hpp"
#include "foothold/harness/record_journal.hpp"
#include "foothold/harness/result_json.hpp"
#include "foothold/learning/cross_validation.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using result_json::numberOrNaN;
using result_json::numberOrNull;

ConditionSummary summarise(const EvaluationCondition& condition, std::vector<EvaluationRun> runs) {
  ConditionSummary s;
  s.name = condition.name;
  s.unavailable = condition.unavailable;
  s.per_run = std::move(runs);
  double sum = 0.0, sum_mean_slip = 0.0;
  int mean_slip_runs = 0;
  for (const EvaluationRun& r : s.per_run) {
    if (!r.error.empty()) continue;
    ++s.runs;
    sum += r.total_slip;
    if (std::isfinite(r.mean_slip)) {
      sum_mean_slip += r.mean_slip;
      ++mean_slip_runs;
    }
    s.falls += r.fell ? 1 : 0;
    s.steps_not_achievable += r.steps_not_achievable;
  }
  s.mean_total_slip = s.runs > 0 ? sum / s.runs : kNaN;
  s.mean_slip = mean_slip_runs > 0 ? sum_mean_slip / mean_slip_runs : kNaN;
  double squares = 0.0;
  for (const EvaluationRun& r : s.per_run) {
    if (r.error.empty())
      squares += (r.total_slip - s.mean_total_slip) * (r.total_slip - s.mean_total_slip);
  }
  s.std_total_slip = s.runs > 1 ? std::sqrt(squares / (s.runs - 1)) : (s.runs == 1 ? 0.0 : kNaN);
  return s;
}

nlohmann::json protocolJson(const EvaluationProtocol& p) {
  return {{"seed", p.seed},
          {"runs", p.runs},
          {"distance_m", p.distance},
          {"terrain",
           {{"kind", "rough"},
            {"size_m", {p.terrain_size.x(), p.terrain_size.y()}},
            {"amplitude_m", p.rough.amplitude},
            {"feature_length_m", p.rough.feature_length},
            {"octaves", p.rough.octaves},
            {"persistence", p.rough.persistence}}},
          {"map_source", std::string(toString(p.map_source))},
          {"selector",
           {{"k", p.selector.k},
            {"window", p.selector.window},
            {"q_max", numberOrNull(p.selector.q_max)}}}};
}

std::string journalIdentity(const std::vector<EvaluationCondition>& conditions,
                            const EvaluationProtocol& protocol) {
  nlohmann::json list = nlohmann::json::array();
  for (const EvaluationCondition& c : conditions) {
    list.push_back({{"name", c.name},
                    {"planner", static_cast<int>(c.planner.kind)},
                    {"flat", c.flat_terrain},
                    {"unavailable", c.unavailable},
                    {"surface", c.planner.surface ? fnv1a64(c.planner.surface->toJson()) : 0},
                    {"model", c.planner.model ? fnv1a64(c.planner.model->toJson()) : 0}});
  }
  return nlohmann::json{
      {"evaluation_journal", 1},
      {"protocol", protocolJson(protocol)},
      {"certainty",
       {protocol.selector.certainty.enabled, protocol.selector.certainty.min_certainty,
        protocol.selector.certainty.exclude_inferred}},
      {"conditions", list}}
      .dump();
}

nlohmann::json runJson(const EvaluationRun& r) {
  return {{"run", r.run},
          {"terrain_seed", r.terrain_seed},
          {"walk_seed", r.walk_seed},
          {"total_slip", numberOrNull(r.total_slip)},
          {"mean_slip", numberOrNull(r.mean_slip)},
          {"slip_samples", r.slip_samples},
          {"fell", r.fell},
          {"completed", r.completed},
          {"steps_not_achievable", r.steps_not_achievable},
          {"distance", numberOrNull(r.distance)},
          {"heading_error", numberOrNull(r.heading_error)},
          {"max_orientation_error", numberOrNull(r.max_orientation_error)},
          {"wall_time", numberOrNull(r.wall_time)},
          {"error", r.error}};
}

EvaluationRun runFromJson(const nlohmann::json& j) {
  EvaluationRun r;
  r.run = jsonIntegerAt<int>(j, "run");
  r.terrain_seed = jsonIntegerAt<std::uint64_t>(j, "terrain_seed");
  r.walk_seed = jsonIntegerAt<std::uint64_t>(j, "walk_seed");
  r.total_slip = numberOrNaN(j, "total_slip");
  r.mean_slip = numberOrNaN(j, "mean_slip");
  r.slip_samples = jsonIntegerAt<int>(j, "slip_samples");
  r.fell = j.at("fell").get<bool>();
  r.completed = j.at("completed").get<bool>();
  r.steps_not_achievable = jsonIntegerAt<int>(j, "steps_not_achievable");
  r.distance = numberOrNaN(j, "distance");
  r.heading_error = numberOrNaN(j, "heading_error");
  r.max_orientation_error = numberOrNaN(j, "max_orientation_error");
  r.wall_time = numberOrNaN(j, "wall_time");
  r.error = j.at("error").get<std::string>();
  return r;
}

}  // namespace

std::vector<SurfaceVariant> paperSurfaceVariants() {
  using enum CoefficientId;
  return {
      {"random-K1K2", CollectionStrategy::kRandom, {kK1, kK2}},
      {"random-K1K2K3", CollectionStrategy::kRandom, {kK1, kK2, kK3}},
      {"primitives-K1K2", CollectionStrategy::kPrimitives, {kK1, kK2}},
      {"primitives-K1K2K3", CollectionStrategy::kPrimitives, {kK1, kK2, kK3}},
  };
}

LearnedSurface learnSurface(const SurfaceVariant& variant, const SampleSet& samples,
                            const LearningParams& params) {
  LearnedSurface learned;
  learned.variant = variant;
  learned.samples = samples.size();
  try {
    const TrainingPoints points = discretiseSamples(samples, variant.inputs, params.bins);
    learned.surface =
        std::make_shared<const DecisionSurface>(DecisionSurface::fit(points, params.fit));
  } catch (const InputError& e) {
    learned.error = e.what();
    return learned;
  }
  // The same learning on held-out trials: how well the surface predicts
  // slip it has not seen. A data set that cannot be split (fewer trials
  // than folds, a fold too small for the degree) keeps its surface and says
  // why it has no validation.
  try {
    const CrossValidation validation =
        crossValidate(samples, variant.inputs, params.bins, params.fit);
    learned.surface = std::make_shared<const DecisionSurface>(
        learned.surface->withValidation(surfaceValidation(validation)));
  } catch (const InputError& e) {
    learned.validation_error = e.what();
  }
  return learned;
}

void EvaluationProtocol::validate() const {
  if (runs < 1 || runs > 1000) throw InputError("evaluation: runs must be in [1, 1000]");
  if (!(std::isfinite(distance) && distance > 0.0 && distance <= 1.5)) {
    throw InputError("evaluation: distance must be in (0, 1.5] m");
  }
  rough.validate();
  if (!(terrain_size.allFinite() && terrain_size.minCoeff() > 0.0)) {
    throw InputError("evaluation: terrain size must be positive");
  }
  selector.validate();
}

std::vector<EvaluationCondition> fig7Conditions(const std::vector<LearnedSurface>& surfaces,
                                                const EvaluationProtocol& protocol) {
  std::vector<EvaluationCondition> conditions;
  const auto baseline = [&](std::string name, PlannerSpec::Kind kind, bool flat) {
    EvaluationCondition c;
    c.name = std::move(name);
    c.planner.kind = kind;
    c.flat_terrain = flat;
    conditions.push_back(std::move(c));
  };
  baseline("flat", PlannerSpec::Kind::kNominal, true);
  baseline("nominal", PlannerSpec::Kind::kNominal, false);
  baseline("random", PlannerSpec::Kind::kRandom, false);
  baseline("heuristic", PlannerSpec::Kind::kHeuristic, false);
  for (const LearnedSurface& s : surfaces) {
    EvaluationCondition c;
    c.name = s.variant.name;
    c.planner.kind = PlannerSpec::Kind::kLearned;
    c.planner.surface = s.surface;
    c.planner.selector = protocol.selector;
    if (!s.surface) c.unavailable = "not learned: " + s.error;
    conditions.push_back(std::move(c));
  }
  return conditions;
}

const ConditionSummary* EvaluationResult::find(std::string_view name) const noexcept {
  for (const ConditionSummary& c : conditions) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

EvaluationResult runEvaluation(const std::vector<EvaluationCondition>& conditions,
                               const EvaluationProtocol& protocol, int jobs,
                               const std::function<void(std::size_t, std::size_t)>& progress,
                               const std::atomic<bool>* stop, const EvaluationJournal& journal) {
  protocol.validate();
  const auto start = std::chrono::steady_clock::now();
  const auto runs = static_cast<std::size_t>(protocol.runs);
  const GridGeometry geometry = terrainGeometry(protocol.terrain_size);

  // The terrains of the runs, shared by every condition.
  std::vector<std::uint64_t> terrain_seeds(runs);
  std::vector<HeightGrid> terrains(runs);
  for (std::size_t r = 0; r < runs; ++r) {
    terrain_seeds[r] = deriveSeed(protocol.seed, SeedStream::kEvaluationTerrain, r);
    terrains[r] = generateRoughTerrain(geometry, protocol.rough, terrain_seeds[r]);
  }
  const HeightGrid flat(geometry, 0.0);

  std::vector<std::vector<EvaluationRun>> results(conditions.size(),
                                                  std::vector<EvaluationRun>(runs));
  for (const EvaluationCondition& c : conditions) {
    if (c.unavailable.empty() && c.planner.kind == PlannerSpec::Kind::kLearned &&
        !c.planner.surface && !c.planner.model) {
      throw InputError("evaluation: condition " + c.name + " has no surface or model");
    }
  }
  JournalPlan plan;
  plan.path = journal.path;
  plan.resume = journal.resume;
  plan.identity = journalIdentity(conditions, protocol);
  plan.items = conditions.size() * runs;
  plan.what = "evaluation";
  plan.how_to_continue = "continue it with the same command";
  JournaledRun<EvaluationRun> journaled(plan, runFromJson, runJson);
  std::vector<std::size_t> items;  // condition · runs + run, not yet journaled
  std::size_t total = 0;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    if (!conditions[c].unavailable.empty()) continue;
    for (std::size_t r = 0; r < runs; ++r) {
      ++total;
      const auto found = journaled.kept().find(c * runs + r);
      if (found != journaled.kept().end()) {
        results[c][r] = found->second;
      } else {
        items.push_back(c * runs + r);
      }
    }
  }
  std::mutex mutex;
  std::size_t done = total - items.size();
  if (progress && done > 0) progress(done, total);
  ParallelOptions parallel;
  parallel.jobs = jobs;
  const auto stopped = [stop] { return stop != nullptr && stop->load(); };
  parallel.stop_requested = stopped;
  forEachTrial(items, parallel, [&](std::size_t item) {
    const std::size_t c = item / runs, r = item % runs;
    const EvaluationCondition& condition = conditions[c];
    WalkSetup setup;
    setup.terrain = condition.flat_terrain ? flat : terrains[r];
    setup.path = {PathSegment{PathSegment::Kind::kForward, protocol.distance}};
    setup.planner = condition.planner;
    setup.map_source = protocol.map_source;
    setup.seed = deriveSeed(protocol.seed, SeedStream::kEvaluationRun, r);
    setup.record_trajectory = false;
    setup.stop = stop;
    EvaluationRun run;
    run.run = static_cast<int>(r);
    run.terrain_seed = condition.flat_terrain ? 0 : terrain_seeds[r];
    run.walk_seed = *setup.seed;
    try {
      const WalkResult w = runWalk(setup);
      run.total_slip = w.total_slip;
      run.mean_slip = w.mean_slip;
      run.slip_samples = w.slip_samples;
      run.fell = w.fell;
      run.completed = w.completed;
      run.steps_not_achievable = w.steps_not_achievable;
      run.distance = w.distance;
      run.heading_error = w.heading_error;
      run.max_orientation_error = w.max_orientation_error;
      run.wall_time = w.wall_time;
    } catch (const SimulationError& e) {
      run.error = e.what();
    }
    // A walk a stop cut short is not a result: it is not journaled.
    if (stopped()) return;
    journaled.append(item, run);
    const std::lock_guard lock(mutex);
    results[c][r] = std::move(run);
    ++done;
    if (progress) progress(done, total);
  });
  if (stopped()) {
    throw InputError("evaluation interrupted after " + std::to_string(done) + " of " +
                     std::to_string(total) + " walks; nothing written" +
                     (journal.path.empty() ? std::string()
                                           : "; the finished walks are kept in " +
                                                 journal.path.string() + " for resuming"));
  }

  EvaluationResult result;
  result.protocol = protocol;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    std::vector<EvaluationRun> runs_of_c;
    if (conditions[c].unavailable.empty()) runs_of_c = std::move(results[c]);
    result.conditions.push_back(summarise(conditions[c], std::move(runs_of_c)));
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void writeEvaluation(const EvaluationResult& result, const std::filesystem::path& dir,
                     const std::string& stem) {
  writeFileAtomically(dir / (stem + ".csv"), [&](std::ostream& out) {
    out << "condition,runs,mean_total_slip,std_total_slip,mean_slip,falls,steps_not_achievable\n";
    for (const ConditionSummary& c : result.conditions) {
      out << c.name << ',' << c.runs << ',' << formatNumber(c.mean_total_slip) << ','
          << formatNumber(c.std_total_slip) << ',' << formatNumber(c.mean_slip) << ',' << c.falls
          << ',' << c.steps_not_achievable << '\n';
    }
  });
  const EvaluationProtocol& p = result.protocol;
  nlohmann::json j;
  j["protocol"] = protocolJson(p);
  j["wall_time_s"] = result.wall_time;
  nlohmann::json conditions = nlohmann::json::array();
  for (const ConditionSummary& c : result.conditions) {
    nlohmann::json cj;
    cj["condition"] = c.name;
    if (!c.unavailable.empty()) cj["unavailable"] = c.unavailable;
    cj["runs"] = c.runs;
    cj["mean_total_slip"] = numberOrNull(c.mean_total_slip);
    cj["std_total_slip"] = numberOrNull(c.std_total_slip);
    cj["mean_slip"] = numberOrNull(c.mean_slip);
    cj["falls"] = c.falls;
    cj["steps_not_achievable"] = c.steps_not_achievable;
    nlohmann::json runs = nlohmann::json::array();
    for (const EvaluationRun& r : c.per_run) {
      nlohmann::json rj = {
          {"run", r.run},
          {"terrain_seed", r.terrain_seed},
          {"walk_seed", r.walk_seed},
          {"total_slip", r.total_slip},
          {"mean_slip", numberOrNull(r.mean_slip)},
          {"slip_samples", r.slip_samples},
          {"fell", r.fell},
          {"completed", r.completed},
          {"steps_not_achievable", r.steps_not_achievable},
          {"distance_m", r.distance},
          {"heading_error_deg", r.heading_error * kDegreesPerRadian},
          {"max_orientation_error_deg", r.max_orientation_error * kDegreesPerRadian},
          {"wall_time_s", r.wall_time}};
      if (!r.error.empty()) rj["error"] = r.error;
      runs.push_back(std::move(rj));
    }
    cj["per_run"] = std::move(runs);
    conditions.push_back(std::move(cj));
  }
  j["conditions"] = std::move(conditions);
  writeFileAtomically(dir / (stem + ".json"), j.dump(2) + "\n");
}

}  // namespace foothold
