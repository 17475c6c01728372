#include "foothold/robot/hexapod_yaml.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/yaml_reader.hpp"

namespace foothold {
namespace {

JointParams readJoint(YamlSection& leg, std::string_view name) {
  YamlSection joint = leg.requireChild(name);
  JointParams params;
  params.length = joint.require<double>("length");
  params.mass = joint.require<double>("mass");
  const Eigen::Vector2d limits = joint.require<Eigen::Vector2d>("limits_deg") * kRadiansPerDegree;
  params.limits = {limits[0], limits[1]};
  params.servo.gain = joint.require<double>("servo_gain");
  params.servo.max_torque = joint.require<double>("max_torque");
  params.servo.max_speed = joint.requireDegrees("max_speed_deg_per_s");
  return params;
}

}  // namespace

HexapodParams parseHexapodParams(std::string_view yaml_text, std::string_view source_name) {
  YamlSection document = YamlSection::parse(yaml_text, std::string(source_name));
  HexapodParams params;
  params.name = document.require<std::string>("name");

  YamlSection trunk = document.requireChild("trunk");
  params.trunk.size = trunk.require<Eigen::Vector3d>("size");
  params.trunk.mass = trunk.require<double>("mass");

  YamlSection leg = document.requireChild("leg");
  params.leg.coxa = readJoint(leg, "coxa");
  params.leg.femur = readJoint(leg, "femur");
  params.leg.tibia = readJoint(leg, "tibia");
  YamlSection foot = leg.requireChild("foot");
  params.leg.foot.radius = foot.require<double>("radius");
  params.leg.foot.friction = foot.require<double>("friction");

  YamlSection mounts = document.requireChild("mounts");
  for (int index = 0; index < kLegCount; ++index) {
    YamlSection mount = mounts.requireChild(legName(index));
    LegMount& target = params.mounts[static_cast<std::size_t>(index)];
    target.position = mount.require<Eigen::Vector3d>("position");
    target.yaw = mount.requireDegrees("yaw_deg");
  }

  YamlSection stance = document.requireChild("nominal_stance");
  params.stance.trunk_height = stance.require<double>("trunk_height");
  params.stance.min_trunk_height = stance.require<double>("min_trunk_height");
  params.stance.max_trunk_height = stance.require<double>("max_trunk_height");
  YamlSection feet = stance.requireChild("feet");
  for (int index = 0; index < kLegCount; ++index) {
    params.stance.feet[static_cast<std::size_t>(index)] =
        feet.require<Eigen::Vector2d>(legName(index));
  }

  // Simulator-only figures: optional, defaulting to HexapodParams.
  YamlSection servo_error = document.child("servo_error");
  servo_error.readDegrees("dead_band_deg", params.servo_error.dead_band);
  servo_error.readDegrees("reference_noise_deg", params.servo_error.reference_noise);
  document.child("imu").readDegrees("angle_noise_deg", params.imu.angle_noise);
  document.finish();
  return params;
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
