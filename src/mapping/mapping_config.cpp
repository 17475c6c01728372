#include "foothold/mapping/mapping_config.hpp"

#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"
#include "foothold/core/yaml_reader.hpp"

namespace foothold {

StructuredLightSensorParams parseSensorParams(std::string_view yaml_text,
                                              const std::string& source) {
  StructuredLightSensorParams p;
  YamlSection root = YamlSection::parse(yaml_text, source);

  YamlSection projector = root.child("projector");
  projector.read("position", p.projector_position);
  projector.readDegrees("roll_deg", p.projector_roll);
  projector.readDegrees("pitch_deg", p.projector_pitch);
  projector.readDegrees("yaw_deg", p.projector_yaw);
  projector.readDegrees("fan_angle_deg", p.fan_angle);
  projector.read("points_per_stripe", p.points_per_stripe);

  root.child("camera").read("position", p.camera_position);

  root.read("frame_rate", p.frame_rate);
  root.read("max_range", p.max_range);
  root.read("occlusion_tolerance", p.occlusion_tolerance);

  YamlSection noise = root.child("noise");
  noise.read("sigma_base", p.noise.sigma_base);
  noise.read("sigma_per_range_squared", p.noise.sigma_per_range_squared);

  YamlSection artifacts = root.child("artifacts");
  artifacts.read("probability_per_frame", p.artifact_probability);
  artifacts.read("magnitude", p.artifact_magnitude);
  artifacts.read("max_points", p.artifact_max_points);

  root.finish();
  root.withSource([&] { p.validate(); });
  return p;
}

StructuredLightSensorParams loadSensorParams(const std::filesystem::path& path) {
  return parseSensorParams(readTextFile(path, "sensor config"),
                           "sensor config '" + path.string() + "'");
}

ElevationMapParams parseElevationMapParams(std::string_view yaml_text,
                                           const ElevationMapParams& base,
                                           const std::string& source) {
  ElevationMapParams p = base;
  YamlSection root = YamlSection::parse(yaml_text, source);
  root.read("size", p.size);
  root.readEnum("filter", p.filter, parseMapFilter);
  root.read("max_certainty", p.max_certainty);
  root.read("pose_sigma_position", p.pose_sigma_position);
  root.read("pose_sigma_angle", p.pose_sigma_angle);
  root.read("gate_sigmas", p.gate_sigmas);
  root.read("gate_margin", p.gate_margin);
  root.read("artifact_max_certainty", p.artifact_max_certainty);
  root.read("artifact_threshold", p.artifact_threshold);
  root.read("neighbourhood_radius", p.neighbourhood_radius);
  root.read("median_min_neighbours", p.median_min_neighbours);
  root.read("fill_min_neighbours", p.fill_min_neighbours);
  root.readNumberOrInfinity("fill_max_spread", p.fill_max_spread);
  root.readEnum("coefficient_smoothing", p.coefficient_smoothing, parseCoefficientSmoothing);
  root.finish();
  root.withSource([&] { p.validate(); });
  return p;
}

ElevationMapParams loadElevationMapParams(const std::filesystem::path& path,
                                          const ElevationMapParams& base) {
  return parseElevationMapParams(readTextFile(path, "map config"), base,
                                 "map config '" + path.string() + "'");
}

MapFilter parseMapFilter(std::string_view text) {
  if (text == "none") return MapFilter::kNone;
  if (text == "cas") return MapFilter::kCas;
  throw InputError("unknown map filter '" + std::string(text) + "' (expected none or cas)");
}

std::string_view mapFilterName(MapFilter filter) noexcept {
  return filter == MapFilter::kNone ? "none" : "cas";
}

}  // namespace foothold
