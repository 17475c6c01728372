#include "gauntlet_journal.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>

#include "foothold/core/error.hpp"
#include "foothold/harness/json_integers.hpp"
#include "foothold/harness/result_json.hpp"
#include "foothold/robot/leg_id.hpp"

namespace foothold::gauntlet_journal {
namespace {

using nlohmann::json;
using result_json::numberOrNaN;
using result_json::numberOrNull;

FallCauseKind fallCauseKind(std::string_view name) {
  if (name == toString(FallCauseKind::kNone)) return FallCauseKind::kNone;
  for (FallCauseKind kind : kFallCauses) {
    if (name == toString(kind)) return kind;
  }
  throw InputError("unknown fall cause '" + std::string(name) + "'");
}

}  // namespace

json walkJson(const GauntletWalk& w) {
  return {{"family", std::string(toString(w.family))},
          {"planner", w.planner},
          {"index", w.index},
          {"scene_seed", w.scene_seed},
          {"walk_seed", w.walk_seed},
          {"start_failed", w.start_failed},
          {"diverged", w.diverged},
          {"error", w.error},
          {"completed", w.completed},
          {"fell", w.fell},
          {"fall_cause",
           {{"kind", std::string(toString(w.fall_cause.kind))},
            {"body_part", w.fall_cause.body_part},
            {"leg", w.fall_cause.leg},
            {"time", numberOrNull(w.fall_cause.time)},
            {"detail", w.fall_cause.detail}}},
          {"mean_slip", numberOrNull(w.mean_slip)},
          {"slip_samples", w.slip_samples},
          {"heading_error", numberOrNull(w.heading_error)},
          {"distance", numberOrNull(w.distance)},
          {"steps_not_achievable", w.steps_not_achievable},
          {"sim_time", numberOrNull(w.sim_time)},
          {"wall_time", numberOrNull(w.wall_time)}};
}

GauntletWalk walkFromJson(const json& j) {
  GauntletWalk w;
  w.family = parseTerrainFamily(j.at("family").get<std::string>());
  w.planner = j.at("planner").get<std::string>();
  w.index = jsonIntegerAt<int>(j, "index");
  w.scene_seed = jsonIntegerAt<std::uint64_t>(j, "scene_seed");
  w.walk_seed = jsonIntegerAt<std::uint64_t>(j, "walk_seed");
  w.start_failed = j.at("start_failed").get<bool>();
  w.diverged = j.at("diverged").get<bool>();
  w.error = j.at("error").get<std::string>();
  w.completed = j.at("completed").get<bool>();
  w.fell = j.at("fell").get<bool>();
  const json& cause = j.at("fall_cause");
  w.fall_cause.kind = fallCauseKind(cause.at("kind").get<std::string>());
  w.fall_cause.body_part = cause.at("body_part").get<std::string>();
  w.fall_cause.leg = jsonIntegerAt<int>(cause, "leg");
  w.fall_cause.time = numberOrNaN(cause, "time");
  w.fall_cause.detail = cause.at("detail").get<std::string>();
  w.mean_slip = numberOrNaN(j, "mean_slip");
  w.slip_samples = jsonIntegerAt<int>(j, "slip_samples");
  w.heading_error = numberOrNaN(j, "heading_error");
  w.distance = numberOrNaN(j, "distance");
  w.steps_not_achievable = jsonIntegerAt<int>(j, "steps_not_achievable");
  w.sim_time = numberOrNaN(j, "sim_time");
  w.wall_time = numberOrNaN(j, "wall_time");
  return w;
}

std::string identity(const GauntletOptions& o) {
  json families = json::array();
  for (TerrainFamily f : o.families)
    families.push_back(std::string(toString(f)));
  json planners = json::array();
  for (const GauntletPlanner& p : o.planners)
    planners.push_back(p.name);
  return json{{"gauntlet_journal", 1},
              {"seed", o.seed},
              {"walks", o.walks},
              {"map_source", std::string(toString(o.map_source))},
              {"planners", planners},
              {"families", families},
              {"context", o.journal_context}}
      .dump();
}

}  // namespace foothold::gauntlet_journal
