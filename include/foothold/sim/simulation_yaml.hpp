// Reading the physics engine's settings (SimulationParams) from YAML.
//
// The robot comes from its model file and the gait from configs/gait.yaml;
// this is the third file a walk takes: the engine's step, solver and contact
// settings and the rules that end a run (configs/simulation.yaml documents
// every key). It lets a user trade accuracy for speed, or check a result
// against ODE's direct solver, without recompiling (docs/simulator.md).
#pragma once

#include <filesystem>
#include <string_view>

#include "foothold/sim/simulation_params.hpp"

namespace foothold {

/// Parses simulation YAML text (keys as in configs/simulation.yaml; every key
/// optional, missing ones keep their defaults; unknown keys, non-numbers and
/// out-of-range values are InputErrors); `source` prefixes error messages.
[[nodiscard]] SimulationParams parseSimulationParams(std::string_view yaml_text,
                                                     std::string_view source = "<simulation yaml>");
/// Reads and parses a simulation file.
[[nodiscard]] SimulationParams loadSimulationParams(const std::filesystem::path& path);

}  // namespace foothold
