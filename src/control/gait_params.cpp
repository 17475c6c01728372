#include "foothold/control/gait_params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"

namespace foothold {
namespace {

// Inclusive or exclusive range check with the YAML key name in the message.
void requireRange(double value, double lo, double hi, bool lo_open, std::string_view key,
                  double shown_scale = 1.0) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    throw InputError("gait parameter " + std::string(key) + ": must be in " +
                     (lo_open ? "(" : "[") + formatRounded(lo / shown_scale) + ", " +
                     formatRounded(hi / shown_scale) + "], got " +
                     formatRounded(value / shown_scale));
  }
}

}  // namespace

std::string_view toString(FootholdTiming timing) noexcept {
  return timing == FootholdTiming::kEndOfSwing ? "end-of-swing" : "before-swing";
}

FootholdTiming parseFootholdTiming(std::string_view text) {
  if (text == "end-of-swing") return FootholdTiming::kEndOfSwing;
  if (text == "before-swing") return FootholdTiming::kBeforeSwing;
  throw InputError("foothold timing '" + std::string(text) +
                   "' is not one of end-of-swing, before-swing");
}

void GaitParams::validate() const {
  requireRange(step_length, 0.0, 0.1, true, "step_length");
  requireRange(lateral_step_length, 0.0, 0.1, true, "lateral_step_length");
  requireRange(turn_step, 0.0, 30.0 * kRadiansPerDegree, true, "turn_step_deg", kRadiansPerDegree);
  requireRange(step_height, 0.0, 0.1, true, "step_height");
  requireRange(cycle_time, 0.1, 10.0, true, "cycle_time");
  if (trunk_height) requireRange(*trunk_height, 0.0, 0.5, true, "trunk_height");
  requireRange(touchdown_angle, 30.0 * kRadiansPerDegree, 90.0 * kRadiansPerDegree, false,
               "touchdown_angle_deg", kRadiansPerDegree);
  requireRange(approach_distance, 0.0, 0.05, true, "approach_distance");
  requireRange(touchdown_speed, 0.0, 1.0, true, "touchdown_speed");
  requireRange(max_reach_depth, 0.0, 0.15, true, "max_reach_depth");
  requireRange(press_depth, 0.0, 0.01, false, "press_depth");
  requireRange(adjust_speed, 0.0, 2.0, true, "adjust_speed");
  requireRange(adjust_clearance, 0.0, 0.05, false, "adjust_clearance");
  requireRange(swing_margin, 0.0, 0.1, false, "swing_margin");
  requireRange(swing_end_radius, 0.0, 0.05, false, "swing_end_radius");
  requireRange(trunk_terrain_clearance, 0.0, 0.1, false, "trunk_terrain_clearance");
  requireRange(trunk_support_clearance, 0.0, 0.1, false, "trunk_support_clearance");
  requireRange(foot_support_radius, 0.0, 0.1, false, "foot_support_radius");
  requireRange(foot_support_drop, 0.0, 1.0, true, "foot_support_drop");
  requireRange(height_rate, 0.0, 1.0, true, "height_rate");
  requireRange(height_search_step, 0.0, 0.05, true, "height_search_step");
  requireRange(levelling_gain, 0.0, 50.0, false, "levelling_gain");
  requireRange(max_levelling, 0.0, 45.0 * kRadiansPerDegree, false, "max_levelling_deg",
               kRadiansPerDegree);
  requireRange(stand_time, 0.0, 10.0, false, "stand_time");
}

GaitParams parseGaitParams(std::string_view yaml_text, std::string_view source) {
  const std::string prefix = std::string(source) + ": ";
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw InputError(prefix + "not valid YAML: " + e.what());
  }
  GaitParams p;
  if (root.IsNull()) return p;  // an empty file keeps every default
  if (!root.IsMap()) throw InputError(prefix + "document must be a mapping");

  struct Field {
    const char* key;
    double* target;
    double scale;
  };
  const Field fields[] = {
      {"step_length", &p.step_length, 1.0},
      {"lateral_step_length", &p.lateral_step_length, 1.0},
      {"turn_step_deg", &p.turn_step, kRadiansPerDegree},
      {"step_height", &p.step_height, 1.0},
      {"cycle_time", &p.cycle_time, 1.0},
      {"touchdown_angle_deg", &p.touchdown_angle, kRadiansPerDegree},
      {"approach_distance", &p.approach_distance, 1.0},
      {"touchdown_speed", &p.touchdown_speed, 1.0},
      {"max_reach_depth", &p.max_reach_depth, 1.0},
      {"press_depth", &p.press_depth, 1.0},
      {"adjust_speed", &p.adjust_speed, 1.0},
      {"adjust_clearance", &p.adjust_clearance, 1.0},
      {"swing_margin", &p.swing_margin, 1.0},
      {"swing_end_radius", &p.swing_end_radius, 1.0},
      {"trunk_terrain_clearance", &p.trunk_terrain_clearance, 1.0},
      {"trunk_support_clearance", &p.trunk_support_clearance, 1.0},
      {"foot_support_radius", &p.foot_support_radius, 1.0},
      {"foot_support_drop", &p.foot_support_drop, 1.0},
      {"height_rate", &p.height_rate, 1.0},
      {"height_search_step", &p.height_search_step, 1.0},
      {"levelling_gain", &p.levelling_gain, 1.0},
      {"max_levelling_deg", &p.max_levelling, kRadiansPerDegree},
      {"stand_time", &p.stand_time, 1.0},
  };
  auto asNumber = [&](const YAML::Node& node, const std::string& key) {
    if (!node.IsScalar()) throw InputError(prefix + key + ": must be a number");
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(prefix + key + ": must be a number, got '" + node.Scalar() + "'");
    }
  };
  for (const auto& entry : root) {
    std::string key;
    try {
      key = entry.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError(prefix + "a key is not a string");
    }
    bool known = false;
    for (const Field& f : fields) {
      if (key == f.key) {
        *f.target = asNumber(entry.second, key) * f.scale;
        known = true;
      }
    }
    if (key == "trunk_height") {
      p.trunk_height = asNumber(entry.second, key);
      known = true;
    } else if (key == "swing_over_mapped_terrain") {
      if (!entry.second.IsScalar()) throw InputError(prefix + key + ": must be true or false");
      try {
        p.swing_over_mapped_terrain = entry.second.as<bool>();
      } catch (const YAML::Exception&) {
        throw InputError(prefix + key + ": must be true or false, got '" + entry.second.Scalar() +
                         "'");
      }
      known = true;
    } else if (key == "select_at") {
      if (!entry.second.IsScalar()) throw InputError(prefix + key + ": must be a string");
      try {
        p.select_at = parseFootholdTiming(entry.second.Scalar());
      } catch (const InputError& e) {
        throw InputError(prefix + key + ": " + e.what());
      }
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

GaitParams loadGaitParams(const std::filesystem::path& path) {
  return parseGaitParams(readTextFile(path, "gait file"), path.filename().string());
}

std::vector<double> footSupportRadii(double foot_radius, const GaitParams& gait) {
  std::vector<double> radii{gait.foot_support_radius};
  if (!(gait.foot_support_radius > 0.0)) return radii;
  for (double r = gait.foot_support_radius - 0.005; r >= foot_radius + 0.002 - 1e-12; r -= 0.005)
    radii.push_back(r);
  return radii;
}

}  // namespace foothold
