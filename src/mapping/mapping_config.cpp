#include "foothold/mapping/mapping_config.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <numbers>
#include <set>
#include <sstream>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"

namespace foothold {
namespace {

// One YAML mapping being read: remembers which keys were used so that the
// rest can be reported as unknown, and names every key by its full path.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, const std::string& source)
      : node_(node), path_(std::move(path)), source_(source) {
    if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
      fail(path_.empty() ? "the document must be a mapping of keys to values"
                         : "'" + path_ + "' must be a mapping");
    }
  }

  template <typename T>
  void read(const std::string& key, T& value) {
    const YAML::Node item = take(key);
    if (!item) return;
    try {
      value = item.as<T>();
    } catch (const YAML::Exception&) {
      fail("'" + name(key) + "' must be " + (std::is_integral_v<T> ? "an integer" : "a number") +
           ", got '" + scalarText(item) + "'");
    }
  }

  void readDegrees(const std::string& key, double& radians) {
    double degrees = radians / kRadiansPerDegree;
    read(key, degrees);
    radians = degrees * kRadiansPerDegree;
  }

  void readString(const std::string& key, std::string& value) {
    const YAML::Node item = take(key);
    if (!item) return;
    if (!item.IsScalar()) fail("'" + name(key) + "' must be a string");
    value = item.Scalar();
  }

  template <int N>
  void readVector(const std::string& key, Eigen::Matrix<double, N, 1>& value) {
    const YAML::Node item = take(key);
    if (!item) return;
    if (!item.IsSequence() || item.size() != static_cast<std::size_t>(N)) {
      fail("'" + name(key) + "' must be a list of " + std::to_string(N) + " numbers");
    }
    for (int k = 0; k < N; ++k) {
      try {
        value[k] = item[static_cast<std::size_t>(k)].as<double>();
      } catch (const YAML::Exception&) {
        fail("'" + name(key) + "' must be a list of " + std::to_string(N) + " numbers");
      }
    }
  }

  Section child(const std::string& key) { return Section(take(key), name(key), source_); }

  // Reports the first key that nothing read.
  void finish() const {
    if (!node_.IsDefined() || !node_.IsMap()) return;
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar())
        fail("keys of '" + (path_.empty() ? "the document" : path_) + "' must be names");
      const std::string key = entry.first.Scalar();
      if (!used_.contains(key)) fail("unknown key '" + name(key) + "'");
    }
  }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(source_ + ": " + what); }

 private:
  YAML::Node take(const std::string& key) {
    used_.insert(key);
    if (!node_.IsDefined() || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& node = node_;  // const lookup never inserts the key
    return node[key];
  }
  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  static std::string scalarText(const YAML::Node& item) {
    if (item.IsScalar()) return item.Scalar();
    std::ostringstream text;
    text << item;
    return text.str();
  }

  YAML::Node node_;
  std::string path_;
  std::string source_;
  std::set<std::string> used_;
};

YAML::Node parseDocument(std::string_view text, const std::string& source) {
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.what());
  }
}

// Runs a validate() and prefixes its message with the source.
template <typename Params>
void validateFrom(const Params& params, const std::string& source) {
  try {
    params.validate();
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace

StructuredLightSensorParams parseSensorParams(std::string_view yaml_text,
                                              const std::string& source) {
  StructuredLightSensorParams p;
  Section root(parseDocument(yaml_text, source), "", source);

  Section projector = root.child("projector");
  projector.readVector<3>("position", p.projector_position);
  projector.readDegrees("roll_deg", p.projector_roll);
  projector.readDegrees("pitch_deg", p.projector_pitch);
  projector.readDegrees("yaw_deg", p.projector_yaw);
  projector.readDegrees("fan_angle_deg", p.fan_angle);
  projector.read("points_per_stripe", p.points_per_stripe);
  projector.finish();

  Section camera = root.child("camera");
  camera.readVector<3>("position", p.camera_position);
  camera.finish();

  root.read("frame_rate", p.frame_rate);
  root.read("max_range", p.max_range);
  root.read("occlusion_tolerance", p.occlusion_tolerance);

  Section noise = root.child("noise");
  noise.read("sigma_base", p.noise.sigma_base);
  noise.read("sigma_per_range_squared", p.noise.sigma_per_range_squared);
  noise.finish();

  Section artifacts = root.child("artifacts");
  artifacts.read("probability_per_frame", p.artifact_probability);
  artifacts.read("magnitude", p.artifact_magnitude);
  artifacts.read("max_points", p.artifact_max_points);
  artifacts.finish();

  root.finish();
  validateFrom(p, source);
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
  Section root(parseDocument(yaml_text, source), "", source);
  root.readVector<2>("size", p.size);
  std::string filter(mapFilterName(p.filter));
  root.readString("filter", filter);
  try {
    p.filter = parseMapFilter(filter);
  } catch (const InputError& e) {
    root.fail(std::string("'filter': ") + e.what());
  }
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
  root.read("fill_max_spread", p.fill_max_spread);
  root.finish();
  validateFrom(p, source);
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
