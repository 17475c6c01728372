// YAML configuration of the mapping module: sensor and elevation-map parameters.
//
// Two small documents, each a mapping whose keys mirror the parameter structs
// (configs/sensor.yaml and configs/elevation_map.yaml hold every key with its
// default and unit). A key left out keeps its default; an unknown key, a
// value of the wrong type or a value out of range is an InputError that names
// the file and the key. Angles are written in degrees in keys that say so
// (pitch_deg) and are radians inside. The map's noise model is not part of
// its file: it must be the sensor's, so callers copy it from the sensor
// parameters.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "foothold/mapping/elevation_map.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"

namespace foothold {

/// Sensor parameters from YAML text; `source` names it in error messages.
[[nodiscard]] StructuredLightSensorParams parseSensorParams(
    std::string_view yaml_text, const std::string& source = "sensor config");
/// Sensor parameters from a YAML file.
[[nodiscard]] StructuredLightSensorParams loadSensorParams(const std::filesystem::path& path);

/// Elevation-map parameters from YAML text, starting from `base` for the keys
/// left out (resolution and sensor_noise always come from `base`).
[[nodiscard]] ElevationMapParams parseElevationMapParams(std::string_view yaml_text,
                                                         const ElevationMapParams& base = {},
                                                         const std::string& source = "map config");
/// Elevation-map parameters from a YAML file.
[[nodiscard]] ElevationMapParams loadElevationMapParams(const std::filesystem::path& path,
                                                        const ElevationMapParams& base = {});

/// "none" / "cas" → MapFilter; InputError naming the text otherwise.
[[nodiscard]] MapFilter parseMapFilter(std::string_view text);
/// MapFilter → "none" / "cas".
[[nodiscard]] std::string_view mapFilterName(MapFilter filter) noexcept;

}  // namespace foothold
