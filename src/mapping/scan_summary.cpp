#include "foothold/mapping/scan_summary.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "foothold/core/atomic_file.hpp"
#include "foothold/mapping/mapping_config.hpp"

namespace foothold {
namespace {

nlohmann::json numberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json fileOrNull(const std::string& file) {
  return file.empty() ? nlohmann::json(nullptr) : nlohmann::json(file);
}

}  // namespace

std::string straightScanSummaryJson(const StraightScanInputs& inputs,
                                    const StructuredLightSensorParams& sensor,
                                    const ElevationMapParams& map, const StraightScanOptions& scan,
                                    const StraightScanSummary& s) {
  const nlohmann::json summary = {
      {"terrain", inputs.terrain},
      {"filter", std::string(mapFilterName(map.filter))},
      {"seed", scan.seed},
      {"sensor_config", fileOrNull(inputs.sensor_config)},
      {"map_config", fileOrNull(inputs.map_config)},
      {"start", {scan.start.x(), scan.start.y()}},
      {"end", {scan.end.x(), scan.end.y()}},
      {"trunk_height_m", scan.trunk_height},
      {"speed_m_per_s", scan.speed},
      {"frame_rate_hz", sensor.frame_rate},
      {"rms_error_m", numberOrNull(s.errors.rms_error)},
      {"max_error_m", numberOrNull(s.errors.max_error)},
      {"p95_error_m", numberOrNull(s.errors.p95_error)},
      {"mean_error_m", numberOrNull(s.errors.mean_error)},
      {"known_fraction", numberOrNull(s.known_fraction)},
      {"known_cells", s.known_cells},
      {"swept_cells", s.swept_cells},
      {"artifacts_injected", s.artifacts_injected},
      {"artifact_cells", s.artifact_cells},
      {"artifacts_surviving", s.artifacts_surviving},
      {"artifacts_surviving_unswept", s.artifacts_surviving_unswept},
      {"artifact_tolerance_m", scan.artifact_tolerance},
      {"artifacts_corrected", s.artifacts_corrected},
      {"holes_filled", s.holes_filled},
      {"frames", s.frames},
      {"points", s.points},
      {"occluded_points", s.occluded},
  };
  return summary.dump(2) + "\n";
}

void writeStraightScanSummary(const std::filesystem::path& path, const StraightScanInputs& inputs,
                              const StructuredLightSensorParams& sensor,
                              const ElevationMapParams& map, const StraightScanOptions& scan,
                              const StraightScanSummary& summary) {
  writeFileAtomically(path, straightScanSummaryJson(inputs, sensor, map, scan, summary));
}

}  // namespace foothold
