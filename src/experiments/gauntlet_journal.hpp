// The records of a benchmark's journal (harness/record_journal.hpp), private
// to the experiments module: the plan's identity line, and every field of a
// walk as JSON (numbers round-trip exactly; NaN is null), so that a resumed
// benchmark writes the same files as one that ran through.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "foothold/experiments/gauntlet.hpp"

namespace foothold::gauntlet_journal {

/// The identity line of `options`' plan: seed, walks, map source, planners,
/// families and the caller's context.
[[nodiscard]] std::string identity(const GauntletOptions& options);

/// Every field of `walk`.
[[nodiscard]] nlohmann::json walkJson(const GauntletWalk& walk);

/// The walk of walkJson; nlohmann::json::exception or InputError on a record
/// that is not one.
[[nodiscard]] GauntletWalk walkFromJson(const nlohmann::json& record);

}  // namespace foothold::gauntlet_journal
