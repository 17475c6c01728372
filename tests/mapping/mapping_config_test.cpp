#include "foothold/mapping/mapping_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

const std::filesystem::path kConfigs = std::filesystem::path(FOOTHOLD_SOURCE_DIR) / "configs";

// The message of the InputError `parse` throws, or "" when it does not throw.
template <typename Parse>
std::string inputErrorOf(Parse parse) {
  try {
    parse();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MappingConfig, ShippedSensorConfigHoldsTheDefaults) {
  const StructuredLightSensorParams loaded = loadSensorParams(kConfigs / "sensor.yaml");
  const StructuredLightSensorParams d;
  EXPECT_EQ(loaded.projector_position, d.projector_position);
  EXPECT_NEAR(loaded.projector_roll, d.projector_roll, 1e-15);
  EXPECT_NEAR(loaded.projector_pitch, d.projector_pitch, 1e-15);
  EXPECT_NEAR(loaded.projector_yaw, d.projector_yaw, 1e-15);
  EXPECT_EQ(loaded.camera_position, d.camera_position);
  EXPECT_NEAR(loaded.fan_angle, d.fan_angle, 1e-15);
  EXPECT_EQ(loaded.points_per_stripe, d.points_per_stripe);
  EXPECT_EQ(loaded.frame_rate, d.frame_rate);
  EXPECT_EQ(loaded.max_range, d.max_range);
  EXPECT_EQ(loaded.occlusion_tolerance, d.occlusion_tolerance);
  EXPECT_EQ(loaded.noise.sigma_base, d.noise.sigma_base);
  EXPECT_EQ(loaded.noise.sigma_per_range_squared, d.noise.sigma_per_range_squared);
  EXPECT_EQ(loaded.artifact_probability, d.artifact_probability);
  EXPECT_EQ(loaded.artifact_magnitude, d.artifact_magnitude);
  EXPECT_EQ(loaded.artifact_max_points, d.artifact_max_points);
}

TEST(MappingConfig, ShippedMapConfigHoldsTheDefaults) {
  const ElevationMapParams loaded = loadElevationMapParams(kConfigs / "elevation_map.yaml");
  const ElevationMapParams d;
  EXPECT_EQ(loaded.size, d.size);
  EXPECT_EQ(loaded.filter, d.filter);
  EXPECT_EQ(loaded.max_certainty, d.max_certainty);
  EXPECT_EQ(loaded.pose_sigma_position, d.pose_sigma_position);
  EXPECT_EQ(loaded.pose_sigma_angle, d.pose_sigma_angle);
  EXPECT_EQ(loaded.gate_sigmas, d.gate_sigmas);
  EXPECT_EQ(loaded.gate_margin, d.gate_margin);
  EXPECT_EQ(loaded.artifact_max_certainty, d.artifact_max_certainty);
  EXPECT_EQ(loaded.artifact_threshold, d.artifact_threshold);
  EXPECT_EQ(loaded.neighbourhood_radius, d.neighbourhood_radius);
  EXPECT_EQ(loaded.median_min_neighbours, d.median_min_neighbours);
  EXPECT_EQ(loaded.fill_min_neighbours, d.fill_min_neighbours);
  EXPECT_EQ(loaded.fill_max_spread, d.fill_max_spread);
  EXPECT_EQ(loaded.coefficient_smoothing, d.coefficient_smoothing);
}

TEST(MappingConfig, ReadsValuesAndConvertsDegrees) {
  const StructuredLightSensorParams p = parseSensorParams(
      "projector: {pitch_deg: 45, points_per_stripe: 64}\n"
      "camera: {position: [0.1, 0.01, 0.0]}\n"
      "artifacts: {probability_per_frame: 0.5}\n");
  EXPECT_NEAR(p.projector_pitch, std::numbers::pi / 4.0, 1e-15);
  EXPECT_EQ(p.points_per_stripe, 64);
  EXPECT_EQ(p.camera_position, Eigen::Vector3d(0.1, 0.01, 0.0));
  EXPECT_EQ(p.artifact_probability, 0.5);
  EXPECT_EQ(p.frame_rate, StructuredLightSensorParams{}.frame_rate);  // left out: default

  ElevationMapParams base;
  base.resolution = 0.01;
  const ElevationMapParams m = parseElevationMapParams(
      "filter: none\nsize: [0.5, 0.4]\ncoefficient_smoothing: none\n", base);
  EXPECT_EQ(m.filter, MapFilter::kNone);
  EXPECT_EQ(m.coefficient_smoothing, CoefficientSmoothing::kNone);
  EXPECT_THROW((void)parseElevationMapParams("coefficient_smoothing: median\n"), InputError);
  EXPECT_EQ(m.size, Eigen::Vector2d(0.5, 0.4));
  EXPECT_EQ(m.resolution, 0.01);
  EXPECT_NO_THROW((void)parseSensorParams(""));  // empty document: all defaults
}

TEST(MappingConfig, UnknownKeysAreNamed) {
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("frame_rat: 30\n");
            }).find("frame_rat: unknown key"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("projector: {colour: red}\n");
            }).find("projector.colour: unknown key"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)parseElevationMapParams("resolution: 0.01\n");
            }).find("resolution: unknown key"),
            std::string::npos);
}

TEST(MappingConfig, BadValuesAreNamed) {
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("projector: {points_per_stripe: 0}\n");
            }).find("points_per_stripe"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("frame_rate: fast\n");
            }).find("frame_rate: must be a number, got 'fast'"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("artifacts: {max_points: 2.5}\n");
            }).find("artifacts.max_points: must be an integer"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("camera: {position: [1, 2]}\n");
            }).find("camera.position: must be a list of 3 numbers"),
            std::string::npos);
  EXPECT_NE(
      inputErrorOf([] { (void)parseSensorParams("noise: 3\n"); }).find("noise: must be a mapping"),
      std::string::npos);
  EXPECT_NE(inputErrorOf([] { (void)parseSensorParams("[1, 2]\n"); }).find("mapping"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("? [1, 2]\n: 3\n");
            }).find("every key must be a plain name"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)parseSensorParams("projector: {pitch_deg: [}\n");
            }).find("not valid YAML"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([] { (void)parseElevationMapParams("filter: median\n"); }).find("median"),
            std::string::npos);
  EXPECT_NE(
      inputErrorOf([] { (void)parseElevationMapParams("gate_sigmas: -2\n"); }).find("gate_sigmas"),
      std::string::npos);
  EXPECT_NE(inputErrorOf([] {
              (void)loadSensorParams("/nonexistent/sensor.yaml");
            }).find("/nonexistent/sensor.yaml"),
            std::string::npos);
}

TEST(MappingConfig, FilterNamesRoundTrip) {
  EXPECT_EQ(parseMapFilter("none"), MapFilter::kNone);
  EXPECT_EQ(parseMapFilter("cas"), MapFilter::kCas);
  EXPECT_EQ(mapFilterName(MapFilter::kCas), "cas");
  EXPECT_THROW((void)parseMapFilter("CAS"), InputError);
}

}  // namespace
}  // namespace foothold
