// The record of a finished rocky scenario (harness/record_journal.hpp),
// private to the experiments module: what lets `reproduce --resume` keep the
// scenario of a stopped reproduction instead of walking it again. Its
// identity is everything the two walks depend on, the learned surface's
// content included; each run is kept as the numbers the findings and the
// report read (its files are on disk beside the journal).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "foothold/experiments/rocky_scenario.hpp"

namespace foothold::rocky_journal {

/// The identity line of a scenario with `params` and the surface `surface`
/// (labelled `surface_name`).
[[nodiscard]] std::string identity(const RockyScenarioParams& params,
                                   const std::string& surface_name, const DecisionSurface& surface);

/// The summary numbers of `run` (its result's scalars and the highest foothold).
[[nodiscard]] nlohmann::json runJson(const RockyRun& run);

/// The run of runJson, with a default setup and no stances or trajectory;
/// nlohmann::json::exception or InputError on a record that is not one.
[[nodiscard]] RockyRun runFromJson(const nlohmann::json& record);

}  // namespace foothold::rocky_journal
