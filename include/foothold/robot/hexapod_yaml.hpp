// Reading a HexapodModel from a YAML robot file.
//
// A robot file (configs/ragno.yaml is the documented example and the default)
// lists the trunk, the shared leg geometry, the six mounts, the nominal stance
// and the simulator's noise figures. Lengths are metres, masses kilograms,
// torques N·m; angles are degrees in keys ending in _deg (converted to radians
// on reading). Parsing is strict: an unknown key, a missing required key, a
// value of the wrong type or out of range is an InputError that names the
// file and the key path (e.g. "x.yaml: leg.femur.length: must be a finite
// number > 0, got -0.07").
// The sections servo_error and imu are optional; their keys default to the
// HexapodParams values. Everything else is required, so a robot file always
// says what robot it is. The parser only builds HexapodParams; the model's
// constructor does the range checks.
#pragma once

#include <filesystem>
#include <string_view>

#include "foothold/robot/hexapod_model.hpp"

namespace foothold {

/// Parses robot YAML text; `source_name` prefixes error messages.
[[nodiscard]] HexapodParams parseHexapodParams(std::string_view yaml_text,
                                               std::string_view source_name = "<robot yaml>");

/// Reads and parses a robot file.
[[nodiscard]] HexapodParams loadHexapodParams(const std::filesystem::path& path);

/// Parses robot YAML text and validates it into a model.
[[nodiscard]] HexapodModel parseHexapodModel(std::string_view yaml_text,
                                             std::string_view source_name = "<robot yaml>");

/// Reads, parses and validates a robot file.
[[nodiscard]] HexapodModel loadHexapodModel(const std::filesystem::path& path);

}  // namespace foothold
