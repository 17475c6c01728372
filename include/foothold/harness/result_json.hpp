// JSON fields that the result files of walks, evaluations and the
// reproduction share, so that a number or a fall reads the same in each.
// JSON has no NaN or infinity: a missing value is null.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "foothold/harness/fall_cause.hpp"

namespace foothold::result_json {

/// A number, or null when it is NaN or infinite (JSON has neither).
inline nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

/// {class, body_part, leg, time_s, detail} of a fall (docs/walk.md).
inline nlohmann::json fallCauseJson(const FallCause& cause) {
  return {{"class", std::string(toString(cause.kind))},
          {"body_part", cause.body_part},
          {"leg", cause.leg >= 0 ? nlohmann::json(std::string(legName(cause.leg)))
                                 : nlohmann::json(nullptr)},
          {"time_s", numberOrNull(cause.time)},
          {"detail", cause.detail}};
}

}  // namespace foothold::result_json
