#include "foothold/control/gait_params.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

TEST(GaitParamsTest, DefaultsAreValid) {
  EXPECT_NO_THROW(GaitParams{}.validate());
}

TEST(GaitParamsTest, ShippedConfigHoldsTheDefaults) {
  const GaitParams p = loadGaitParams(std::string(FOOTHOLD_SOURCE_DIR) + "/configs/gait.yaml");
  const GaitParams d;
  EXPECT_DOUBLE_EQ(p.step_length, d.step_length);
  EXPECT_DOUBLE_EQ(p.lateral_step_length, d.lateral_step_length);
  EXPECT_NEAR(p.turn_step, d.turn_step, 1e-15);
  EXPECT_DOUBLE_EQ(p.step_height, d.step_height);
  EXPECT_DOUBLE_EQ(p.cycle_time, d.cycle_time);
  EXPECT_FALSE(p.trunk_height.has_value());
  EXPECT_NEAR(p.touchdown_angle, d.touchdown_angle, 1e-15);
  EXPECT_DOUBLE_EQ(p.approach_distance, d.approach_distance);
  EXPECT_DOUBLE_EQ(p.touchdown_speed, d.touchdown_speed);
  EXPECT_DOUBLE_EQ(p.max_reach_depth, d.max_reach_depth);
  EXPECT_DOUBLE_EQ(p.press_depth, d.press_depth);
  EXPECT_DOUBLE_EQ(p.adjust_speed, d.adjust_speed);
  EXPECT_DOUBLE_EQ(p.adjust_clearance, d.adjust_clearance);
  EXPECT_DOUBLE_EQ(p.swing_margin, d.swing_margin);
  EXPECT_EQ(p.swing_over_mapped_terrain, d.swing_over_mapped_terrain);
  EXPECT_DOUBLE_EQ(p.swing_end_radius, d.swing_end_radius);
  EXPECT_DOUBLE_EQ(p.swing_reflex_lift, d.swing_reflex_lift);
  EXPECT_DOUBLE_EQ(p.swing_reflex_speed, d.swing_reflex_speed);
  EXPECT_EQ(p.select_at, d.select_at);
  EXPECT_DOUBLE_EQ(p.trunk_terrain_clearance, d.trunk_terrain_clearance);
  EXPECT_DOUBLE_EQ(p.trunk_support_clearance, d.trunk_support_clearance);
  EXPECT_DOUBLE_EQ(p.foot_support_radius, d.foot_support_radius);
  EXPECT_DOUBLE_EQ(p.foot_support_drop, d.foot_support_drop);
  EXPECT_EQ(p.unachievable_fallback, d.unachievable_fallback);
  EXPECT_EQ(d.unachievable_fallback, UnachievableFallback::kNominal);
  EXPECT_DOUBLE_EQ(p.height_rate, d.height_rate);
  EXPECT_DOUBLE_EQ(p.height_search_step, d.height_search_step);
  EXPECT_DOUBLE_EQ(p.levelling_gain, d.levelling_gain);
  EXPECT_NEAR(p.max_levelling, d.max_levelling, 1e-15);
  EXPECT_DOUBLE_EQ(p.pitch_follows_footholds, d.pitch_follows_footholds);
  EXPECT_EQ(p.pitch_steps_only, d.pitch_steps_only);
  EXPECT_DOUBLE_EQ(p.pitch_dead_band, d.pitch_dead_band);
  EXPECT_DOUBLE_EQ(p.stand_time, d.stand_time);
}

TEST(GaitParamsTest, ShippedStepsConfigFollowsTheStepsOnly) {
  const GaitParams p =
      loadGaitParams(std::string(FOOTHOLD_SOURCE_DIR) + "/configs/gait-follow-steps.yaml");
  const GaitParams d;
  EXPECT_DOUBLE_EQ(p.pitch_follows_footholds, 1.0);
  EXPECT_TRUE(p.pitch_steps_only);
  EXPECT_NEAR(p.pitch_dead_band, 4.0 * std::numbers::pi / 180.0, 1e-15);
  // Everything else is the default gait.
  EXPECT_DOUBLE_EQ(p.step_length, d.step_length);
  EXPECT_DOUBLE_EQ(p.levelling_gain, d.levelling_gain);
}

TEST(GaitParamsTest, ParsesValuesAndConvertsDegrees) {
  const GaitParams p = parseGaitParams(
      "step_length: 0.05\nturn_step_deg: 10\ntrunk_height: 0.05\nselect_at: before-swing\n"
      "swing_end_radius: 0\npitch_follows_footholds: 0.5\npitch_steps_only: true\n"
      "pitch_dead_band_deg: 4\nunachievable_fallback: relaxed\n");
  EXPECT_EQ(p.unachievable_fallback, UnachievableFallback::kRelaxed);
  EXPECT_DOUBLE_EQ(p.pitch_follows_footholds, 0.5);
  EXPECT_TRUE(p.pitch_steps_only);
  EXPECT_NEAR(p.pitch_dead_band, 4.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.swing_end_radius, 0.0);
  EXPECT_DOUBLE_EQ(p.step_length, 0.05);
  EXPECT_NEAR(p.turn_step, 10.0 * std::numbers::pi / 180.0, 1e-15);
  ASSERT_TRUE(p.trunk_height.has_value());
  EXPECT_DOUBLE_EQ(*p.trunk_height, 0.05);
  EXPECT_EQ(p.select_at, FootholdTiming::kBeforeSwing);
  EXPECT_NO_THROW((void)parseGaitParams(""));
}

void expectError(const std::string& yaml, const std::string& fragment) {
  try {
    (void)parseGaitParams(yaml, "g.yaml");
    FAIL() << "no error for: " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("g.yaml"), std::string::npos) << e.what();
  }
}

TEST(GaitParamsTest, RejectsBadInputNamingTheKey) {
  expectError("step_lenght: 0.04\n", "step_lenght: unknown key");
  expectError("step_length: -0.01\n", "step_length");
  expectError("step_length: fast\n", "step_length: must be a number");
  expectError("cycle_time: 0\n", "cycle_time");
  expectError("touchdown_angle_deg: 95\n", "touchdown_angle_deg");
  expectError("select_at: sometime\n", "select_at");
  expectError("swing_end_radius: 0.06\n", "swing_end_radius");
  expectError("swing_end_radius: -0.001\n", "swing_end_radius");
  expectError("swing_reflex_lift: 0.06\n", "swing_reflex_lift");
  expectError("swing_reflex_speed: 0\n", "swing_reflex_speed");
  expectError("pitch_follows_footholds: 1.5\n", "pitch_follows_footholds");
  expectError("pitch_follows_footholds: -0.1\n", "pitch_follows_footholds");
  expectError("pitch_dead_band_deg: 50\n", "pitch_dead_band_deg");
  expectError("pitch_dead_band_deg: -1\n", "pitch_dead_band_deg");
  expectError("pitch_steps_only: sometimes\n", "pitch_steps_only");
  expectError("unachievable_fallback: random\n", "unachievable_fallback");
  expectError("[1, 2]\n", "mapping");
  expectError("step_length: [0.1]\n", "step_length");
}

TEST(GaitParamsTest, FootholdTimingNames) {
  EXPECT_EQ(parseFootholdTiming(toString(FootholdTiming::kEndOfSwing)),
            FootholdTiming::kEndOfSwing);
  EXPECT_EQ(parseFootholdTiming(toString(FootholdTiming::kBeforeSwing)),
            FootholdTiming::kBeforeSwing);
  EXPECT_THROW((void)parseFootholdTiming("end"), InputError);
}

TEST(GaitParamsTest, UnachievableFallbackNames) {
  for (UnachievableFallback f : {UnachievableFallback::kNominal, UnachievableFallback::kRelaxed}) {
    EXPECT_EQ(parseUnachievableFallback(toString(f)), f);
  }
  EXPECT_EQ(toString(UnachievableFallback::kRelaxed), "relaxed");
  EXPECT_THROW((void)parseUnachievableFallback("Nominal"), InputError);
}

}  // namespace
}  // namespace foothold
