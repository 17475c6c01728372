#include "foothold/control/gait_params.hpp"

#include <cmath>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "foothold/core/text_file.hpp"
#include "foothold/core/yaml_reader.hpp"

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

std::string_view toString(UnachievableFallback fallback) noexcept {
  return fallback == UnachievableFallback::kNominal ? "nominal" : "relaxed";
}

UnachievableFallback parseUnachievableFallback(std::string_view text) {
  if (text == "nominal") return UnachievableFallback::kNominal;
  if (text == "relaxed") return UnachievableFallback::kRelaxed;
  throw InputError("fallback '" + std::string(text) + "' is not one of nominal, relaxed");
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
  requireRange(swing_reflex_lift, 0.0, 0.05, false, "swing_reflex_lift");
  requireRange(swing_reflex_speed, 0.0, 1.0, true, "swing_reflex_speed");
  requireRange(trunk_terrain_clearance, 0.0, 0.1, false, "trunk_terrain_clearance");
  requireRange(trunk_support_clearance, 0.0, 0.1, false, "trunk_support_clearance");
  requireRange(foot_support_radius, 0.0, 0.1, false, "foot_support_radius");
  requireRange(foot_support_drop, 0.0, 1.0, true, "foot_support_drop");
  requireRange(height_rate, 0.0, 1.0, true, "height_rate");
  requireRange(height_search_step, 0.0, 0.05, true, "height_search_step");
  requireRange(levelling_gain, 0.0, 50.0, false, "levelling_gain");
  requireRange(max_levelling, 0.0, 45.0 * kRadiansPerDegree, false, "max_levelling_deg",
               kRadiansPerDegree);
  requireRange(pitch_follows_footholds, 0.0, 1.0, false, "pitch_follows_footholds");
  requireRange(pitch_dead_band, 0.0, 45.0 * kRadiansPerDegree, false, "pitch_dead_band_deg",
               kRadiansPerDegree);
  requireRange(stand_time, 0.0, 10.0, false, "stand_time");
}

GaitParams parseGaitParams(std::string_view yaml_text, std::string_view source) {
  YamlSection root = YamlSection::parse(yaml_text, std::string(source));
  GaitParams p;
  root.read("step_length", p.step_length);
  root.read("lateral_step_length", p.lateral_step_length);
  root.readDegrees("turn_step_deg", p.turn_step);
  root.read("step_height", p.step_height);
  root.read("cycle_time", p.cycle_time);
  root.read("trunk_height", p.trunk_height);

  root.readDegrees("touchdown_angle_deg", p.touchdown_angle);
  root.read("approach_distance", p.approach_distance);
  root.read("touchdown_speed", p.touchdown_speed);
  root.read("max_reach_depth", p.max_reach_depth);
  root.read("press_depth", p.press_depth);
  root.read("adjust_speed", p.adjust_speed);
  root.read("adjust_clearance", p.adjust_clearance);

  root.read("swing_margin", p.swing_margin);
  root.read("swing_over_mapped_terrain", p.swing_over_mapped_terrain);
  root.read("swing_end_radius", p.swing_end_radius);
  root.read("swing_reflex_lift", p.swing_reflex_lift);
  root.read("swing_reflex_speed", p.swing_reflex_speed);
  root.readEnum("select_at", p.select_at, parseFootholdTiming);

  root.read("trunk_terrain_clearance", p.trunk_terrain_clearance);
  root.read("trunk_support_clearance", p.trunk_support_clearance);
  root.read("foot_support_radius", p.foot_support_radius);
  root.read("foot_support_drop", p.foot_support_drop);
  root.readEnum("unachievable_fallback", p.unachievable_fallback, parseUnachievableFallback);
  root.read("height_rate", p.height_rate);
  root.read("height_search_step", p.height_search_step);

  root.read("levelling_gain", p.levelling_gain);
  root.readDegrees("max_levelling_deg", p.max_levelling);
  root.read("pitch_follows_footholds", p.pitch_follows_footholds);
  root.read("pitch_steps_only", p.pitch_steps_only);
  root.readDegrees("pitch_dead_band_deg", p.pitch_dead_band);
  root.read("stand_time", p.stand_time);
  root.finish();
  root.withSource([&] { p.validate(); });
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
