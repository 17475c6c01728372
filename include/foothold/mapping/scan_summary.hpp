// The summary file of a straight scan: what was scanned with what, and how
// good the map came out (docs/mapping.md, `foothold scan`).
//
// One JSON object: the inputs (terrain file, sensor and map configs, filter,
// seed), the trunk's path and speed, the map's errors against the true
// terrain and the artifact counts of a StraightScanSummary. An undefined
// statistic (no known cell) is null, as JSON has no NaN.
#pragma once

#include <filesystem>
#include <string>

#include "foothold/mapping/elevation_map.hpp"
#include "foothold/mapping/straight_scan.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"

namespace foothold {

/// Where a scan's inputs came from (an empty config = the built-in defaults).
struct StraightScanInputs {
  std::string terrain;        ///< the terrain file
  std::string sensor_config;  ///< the sensor's YAML file
  std::string map_config;     ///< the elevation map's YAML file
};

/// The summary as JSON text (two-space indent, a final newline).
[[nodiscard]] std::string straightScanSummaryJson(const StraightScanInputs& inputs,
                                                  const StructuredLightSensorParams& sensor,
                                                  const ElevationMapParams& map,
                                                  const StraightScanOptions& scan,
                                                  const StraightScanSummary& summary);

/// Writes straightScanSummaryJson(...) to `path` atomically.
void writeStraightScanSummary(const std::filesystem::path& path, const StraightScanInputs& inputs,
                              const StructuredLightSensorParams& sensor,
                              const ElevationMapParams& map, const StraightScanOptions& scan,
                              const StraightScanSummary& summary);

}  // namespace foothold
