#include "foothold/robot/hexapod_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"

namespace foothold {
namespace {

/// One YAML mapping being read, with its key path for error messages. The
/// allowed keys are declared up front so that a misspelt key is reported as
/// unknown before anything else is looked at.
class Section {
 public:
  Section(YAML::Node node, std::string path, std::string_view source,
          std::initializer_list<std::string_view> allowed)
      : Section(std::move(node), std::move(path), source,
                std::span<const std::string_view>(allowed.begin(), allowed.size())) {}

  Section(YAML::Node node, std::string path, std::string_view source,
          std::span<const std::string_view> allowed)
      : node_(std::move(node)), path_(std::move(path)), source_(source) {
    if (!node_.IsMap()) fail(path_.empty() ? "document" : path_, "must be a mapping");
    for (const auto& entry : node_) {
      std::string key;
      try {
        key = entry.first.as<std::string>();
      } catch (const YAML::Exception&) {
        fail(path_.empty() ? "document" : path_, "has a key that is not a string");
      }
      bool known = false;
      for (std::string_view candidate : allowed)
        known = known || candidate == key;
      if (!known) fail(keyPath(key), "unknown key");
    }
  }

  [[nodiscard]] bool has(std::string_view key) const {
    return static_cast<bool>(node_[std::string(key)]);
  }

  [[nodiscard]] Section section(std::string_view key,
                                std::initializer_list<std::string_view> allowed) const {
    return Section(required(key), keyPath(key), source_, allowed);
  }

  [[nodiscard]] Section section(std::string_view key,
                                std::span<const std::string_view> allowed) const {
    return Section(required(key), keyPath(key), source_, allowed);
  }

  [[nodiscard]] std::optional<Section> optionalSection(
      std::string_view key, std::initializer_list<std::string_view> allowed) const {
    if (!has(key)) return std::nullopt;
    return Section(node_[std::string(key)], keyPath(key), source_, allowed);
  }

  [[nodiscard]] double number(std::string_view key) const {
    return toNumber(required(key), keyPath(key));
  }

  /// The value if present, else `fallback`.
  [[nodiscard]] double number(std::string_view key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }

  [[nodiscard]] std::string text(std::string_view key) const {
    const YAML::Node value = required(key);
    if (!value.IsScalar()) fail(keyPath(key), "must be a string");
    return value.as<std::string>();
  }

  /// A sequence of exactly N finite numbers.
  template <int N>
  [[nodiscard]] Eigen::Matrix<double, N, 1> vector(std::string_view key) const {
    const YAML::Node value = required(key);
    const std::string path = keyPath(key);
    if (!value.IsSequence() || value.size() != static_cast<std::size_t>(N)) {
      fail(path, "must be a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> result;
    for (int i = 0; i < N; ++i) {
      result[i] =
          toNumber(value[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]");
    }
    return result;
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(std::string(source_) + ": " + key + ": " + what);
  }

 private:
  [[nodiscard]] std::string keyPath(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }

  [[nodiscard]] YAML::Node required(std::string_view key) const {
    YAML::Node value = node_[std::string(key)];
    if (!value || value.IsNull()) fail(keyPath(key), "missing required key");
    return value;
  }

  [[nodiscard]] double toNumber(const YAML::Node& value, const std::string& path) const {
    double number = 0.0;
    if (!value.IsScalar()) fail(path, "must be a number");
    try {
      number = value.as<double>();
    } catch (const YAML::Exception&) {
      fail(path, "must be a number, got '" + value.Scalar() + "'");
    }
    if (!std::isfinite(number)) fail(path, "must be a finite number");
    return number;
  }

  YAML::Node node_;
  std::string path_;
  std::string_view source_;
};

JointParams readJoint(const Section& leg, std::string_view name) {
  const Section joint = leg.section(
      name, {"length", "mass", "limits_deg", "servo_gain", "max_torque", "max_speed_deg_per_s"});
  JointParams params;
  params.length = joint.number("length");
  params.mass = joint.number("mass");
  const Eigen::Vector2d limits = joint.vector<2>("limits_deg") * kRadiansPerDegree;
  params.limits = {limits[0], limits[1]};
  params.servo.gain = joint.number("servo_gain");
  params.servo.max_torque = joint.number("max_torque");
  params.servo.max_speed = joint.number("max_speed_deg_per_s") * kRadiansPerDegree;
  return params;
}

constexpr std::array<std::string_view, kLegCount> kLegNameKeys = {"LF", "LM", "LR",
                                                                  "RF", "RM", "RR"};

HexapodParams readParams(const YAML::Node& root, std::string_view source) {
  const Section document(
      root, "", source, {"name", "trunk", "leg", "mounts", "nominal_stance", "servo_error", "imu"});
  HexapodParams params;
  params.name = document.text("name");

  const Section trunk = document.section("trunk", {"size", "mass"});
  params.trunk.size = trunk.vector<3>("size");
  params.trunk.mass = trunk.number("mass");

  const Section leg = document.section("leg", {"coxa", "femur", "tibia", "foot"});
  params.leg.coxa = readJoint(leg, "coxa");
  params.leg.femur = readJoint(leg, "femur");
  params.leg.tibia = readJoint(leg, "tibia");
  const Section foot = leg.section("foot", {"radius", "friction"});
  params.leg.foot.radius = foot.number("radius");
  params.leg.foot.friction = foot.number("friction");

  const Section mounts = document.section("mounts", kLegNameKeys);
  for (int index = 0; index < kLegCount; ++index) {
    const Section mount = mounts.section(legName(index), {"position", "yaw_deg"});
    LegMount& target = params.mounts[static_cast<std::size_t>(index)];
    target.position = mount.vector<3>("position");
    target.yaw = mount.number("yaw_deg") * kRadiansPerDegree;
  }

  const Section stance = document.section(
      "nominal_stance", {"trunk_height", "min_trunk_height", "max_trunk_height", "feet"});
  params.stance.trunk_height = stance.number("trunk_height");
  params.stance.min_trunk_height = stance.number("min_trunk_height");
  params.stance.max_trunk_height = stance.number("max_trunk_height");
  const Section feet = stance.section("feet", kLegNameKeys);
  for (int index = 0; index < kLegCount; ++index) {
    params.stance.feet[static_cast<std::size_t>(index)] = feet.vector<2>(legName(index));
  }

  // Simulator-only figures: optional, defaulting to HexapodParams.
  if (const auto servo_error =
          document.optionalSection("servo_error", {"dead_band_deg", "reference_noise_deg"})) {
    params.servo_error.dead_band =
        servo_error->number("dead_band_deg", params.servo_error.dead_band / kRadiansPerDegree) *
        kRadiansPerDegree;
    params.servo_error.reference_noise =
        servo_error->number("reference_noise_deg",
                            params.servo_error.reference_noise / kRadiansPerDegree) *
        kRadiansPerDegree;
  }
  if (const auto imu = document.optionalSection("imu", {"angle_noise_deg"})) {
    params.imu.angle_noise =
        imu->number("angle_noise_deg", params.imu.angle_noise / kRadiansPerDegree) *
        kRadiansPerDegree;
  }
  return params;
}

}  // namespace

HexapodParams parseHexapodParams(std::string_view yaml_text, std::string_view source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& error) {
    throw InputError(std::string(source_name) + ": not valid YAML: " + error.what());
  }
  return readParams(root, source_name);
}

HexapodParams loadHexapodParams(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError("robot file '" + path.string() + "': cannot be opened");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw InputError("robot file '" + path.string() + "': read error");
  return parseHexapodParams(text.str(), path.string());
}

HexapodModel parseHexapodModel(std::string_view yaml_text, std::string_view source_name) {
  HexapodParams params = parseHexapodParams(yaml_text, source_name);
  try {
    return HexapodModel(std::move(params));
  } catch (const InputError& error) {
    throw InputError(std::string(source_name) + ": " + error.what());
  }
}

HexapodModel loadHexapodModel(const std::filesystem::path& path) {
  HexapodParams params = loadHexapodParams(path);
  try {
    return HexapodModel(std::move(params));
  } catch (const InputError& error) {
    throw InputError(path.string() + ": " + error.what());
  }
}

}  // namespace foothold
