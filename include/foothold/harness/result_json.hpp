// JSON fields that the result files of walks, evaluations and the
// reproduction share, so that a number or a fall reads the same in each.
// JSON has no NaN or infinity: a missing value is null.
#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "foothold/harness/fall_cause.hpp"

namespace foothold::result_json {

/// A number, or null when it is NaN or infinite (JSON has neither).
inline nlohmann::json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

/// The number at `key` of `j`, NaN when it is null (numberOrNull's inverse);
/// nlohmann::json::exception when the key is missing or not a number.
inline double numberOrNaN(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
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
