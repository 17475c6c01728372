#include "foothold/sim/simulation_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"

namespace foothold {
namespace {

double asNumber(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  if (!node.IsScalar()) throw InputError(prefix + key + ": must be a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(prefix + key + ": must be a number, got '" + node.Scalar() + "'");
  }
  // validate() lets some fields be any finite value; NaN and infinities are never meant.
  if (!std::isfinite(value))
    throw InputError(prefix + key + ": must be finite, got " + node.Scalar());
  return value;
}

int asInteger(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  const double value = asNumber(node, prefix, key);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    throw InputError(prefix + key + ": must be a whole number, got " + node.Scalar());
  }
  return static_cast<int>(value);
}

bool asBool(const YAML::Node& node, const std::string& prefix, const std::string& key) {
  if (node.IsScalar()) {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
    }
  }
  throw InputError(prefix + key + ": must be true or false" +
                   (node.IsScalar() ? ", got '" + node.Scalar() + "'" : std::string()));
}

}  // namespace

SimulationParams parseSimulationParams(std::string_view yaml_text, std::string_view source) {
  const std::string prefix = std::string(source) + ": ";
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw InputError(prefix + "not valid YAML: " + e.what());
  }
  SimulationParams p;
  if (root.IsNull()) return p;  // an empty file keeps every default
  if (!root.IsMap()) throw InputError(prefix + "document must be a mapping");

  struct RealField {
    const char* key;
    double* target;
    double scale;  // YAML unit → SI
  };
  const RealField reals[] = {
      {"time_step", &p.time_step, 1.0},
      {"solver_relaxation", &p.solver_relaxation, 1.0},
      {"erp", &p.erp, 1.0},
      {"cfm", &p.cfm, 1.0},
      {"contact_erp", &p.contact_erp, 1.0},
      {"contact_cfm", &p.contact_cfm, 1.0},
      {"servo_frame_period", &p.servo_frame_period, 1.0},
      {"fall_angle_deg", &p.fall_angle, kRadiansPerDegree},
      {"trunk_contact_tolerance", &p.trunk_contact_tolerance, 1.0},
      {"trunk_sample_spacing", &p.trunk_sample_spacing, 1.0},
      {"edge_margin", &p.edge_margin, 1.0},
      {"max_linear_speed", &p.max_linear_speed, 1.0},
      {"max_angular_speed", &p.max_angular_speed, 1.0},
  };
  for (const auto& entry : root) {
    std::string key;
    try {
      key = entry.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError(prefix + "a key is not a string");
    }
    bool known = false;
    for (const RealField& f : reals) {
      if (key == f.key) {
        *f.target = asNumber(entry.second, prefix, key) * f.scale;
        known = true;
      }
    }
    if (key == "solver_iterations") {
      p.solver_iterations = asInteger(entry.second, prefix, key);
      known = true;
    } else if (key == "max_contacts_per_foot") {
      p.max_contacts_per_foot = asInteger(entry.second, prefix, key);
      known = true;
    } else if (key == "direct_solver") {
      p.direct_solver = asBool(entry.second, prefix, key);
      known = true;
    }
    if (!known) throw InputError(prefix + key + ": unknown key");
  }
  try {
    p.validate();
  } catch (const InputError& e) {
    throw InputError(prefix + e.what());
  }
  return p;
}

SimulationParams loadSimulationParams(const std::filesystem::path& path) {
  return parseSimulationParams(readTextFile(path, "simulation file"), path.filename().string());
}

}  // namespace foothold
