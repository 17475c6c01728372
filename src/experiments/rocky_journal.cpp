#include "rocky_journal.hpp"

#include <string_view>

#include "foothold/core/error.hpp"
#include "foothold/core/fnv1a.hpp"
#include "foothold/harness/json_integers.hpp"
#include "foothold/harness/result_json.hpp"

namespace foothold::rocky_journal {
namespace {

using nlohmann::json;
using result_json::numberOrNaN;
using result_json::numberOrNull;

SimulationStatus simulationStatus(std::string_view name) {
  for (SimulationStatus s : {SimulationStatus::kRunning, SimulationStatus::kFellTilt,
                             SimulationStatus::kFellTrunkContact, SimulationStatus::kLeftTerrain}) {
    if (name == toString(s)) return s;
  }
  throw InputError("unknown simulation status '" + std::string(name) + "'");
}

}  // namespace

std::string identity(const RockyScenarioParams& params, const std::string& surface_name,
                     const DecisionSurface& surface) {
  const LearnedPlannerParams& s = params.selector;
  return json{{"rocky_journal", 1},
              {"terrain_seed", params.terrain_seed},
              {"seed", params.seed},
              {"path", params.path},
              {"map_source", std::string(toString(params.map_source))},
              {"record_scene", params.record_scene},
              {"selector",
               {{"k", s.k},
                {"window", s.window},
                {"q_max", numberOrNull(s.q_max)},
                {"certainty",
                 {s.certainty.enabled, s.certainty.min_certainty, s.certainty.exclude_inferred}}}},
              {"surface", {{"name", surface_name}, {"fnv1a64", fnv1a64(surface.toJson())}}}}
      .dump();
}

json runJson(const RockyRun& run) {
  const WalkResult& r = run.result;
  return {{"planner", r.planner},
          {"seed", r.seed},
          {"status", std::string(toString(r.status))},
          {"completed", r.completed},
          {"timed_out", r.timed_out},
          {"fell", r.fell},
          {"fall_time", numberOrNull(r.fall_time)},
          {"distance", numberOrNull(r.distance)},
          {"final_heading", numberOrNull(r.final_heading)},
          {"commanded_heading", numberOrNull(r.commanded_heading)},
          {"heading_error", numberOrNull(r.heading_error)},
          {"max_orientation_error", numberOrNull(r.max_orientation_error)},
          {"mean_slip", numberOrNull(r.mean_slip)},
          {"total_slip", numberOrNull(r.total_slip)},
          {"slip_samples", r.slip_samples},
          {"steps_not_achievable", r.steps_not_achievable},
          {"sim_time", numberOrNull(r.sim_time)},
          {"wall_time", numberOrNull(r.wall_time)},
          {"highest_foothold", numberOrNull(run.highest_foothold)}};
}

RockyRun runFromJson(const json& j) {
  RockyRun run;
  WalkResult& r = run.result;
  r.planner = j.at("planner").get<std::string>();
  r.seed = jsonIntegerAt<std::uint64_t>(j, "seed");
  r.status = simulationStatus(j.at("status").get<std::string>());
  r.completed = j.at("completed").get<bool>();
  r.timed_out = j.at("timed_out").get<bool>();
  r.fell = j.at("fell").get<bool>();
  r.fall_time = numberOrNaN(j, "fall_time");
  r.distance = numberOrNaN(j, "distance");
  r.final_heading = numberOrNaN(j, "final_heading");
  r.commanded_heading = numberOrNaN(j, "commanded_heading");
  r.heading_error = numberOrNaN(j, "heading_error");
  r.max_orientation_error = numberOrNaN(j, "max_orientation_error");
  r.mean_slip = numberOrNaN(j, "mean_slip");
  r.total_slip = numberOrNaN(j, "total_slip");
  r.slip_samples = jsonIntegerAt<int>(j, "slip_samples");
  r.steps_not_achievable = jsonIntegerAt<int>(j, "steps_not_achievable");
  r.sim_time = numberOrNaN(j, "sim_time");
  r.wall_time = numberOrNaN(j, "wall_time");
  run.highest_foothold = numberOrNaN(j, "highest_foothold");
  return run;
}

}  // namespace foothold::rocky_journal
