#include "foothold/mapping/structured_light_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "foothold/core/error.hpp"
#include "mapping/test_terrains.hpp"

namespace foothold {
namespace {

// The defaults with noise and artifacts switched off: exact geometry.
StructuredLightSensorParams quietParams() {
  StructuredLightSensorParams p;
  p.noise.sigma_base = 0.0;
  p.noise.sigma_per_range_squared = 0.0;
  p.artifact_probability = 0.0;
  return p;
}

Eigen::Isometry3d trunkAt(double x, double y, double z, double yaw = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, z);
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

// 1 m × 1 m around y = 0, starting at x = 0, 5 mm cells.
HeightGrid flatGround(double z) {
  return test::planeTerrain(200, 200, 0.005, 0.0, 0.0, z, Eigen::Vector2d(0.0, -0.5));
}

TEST(StructuredLightSensor, FlatTerrainWithoutNoiseGivesExactHeights) {
  const HeightGrid terrain = flatGround(0.03);
  const HeightfieldRaycaster caster(terrain);
  const StructuredLightSensorParams params = quietParams();
  const StructuredLightSensor sensor(params);
  std::mt19937_64 rng(test::kTestSeed);
  SensorFrame frame;
  sensor.scan(caster, trunkAt(0.1, 0.0, 0.13), rng, frame);

  ASSERT_EQ(frame.points.size(), 200u);
  EXPECT_EQ(frame.occluded, 0);
  EXPECT_EQ(frame.artifacts, 0);
  // The laser plane meets the ground in a straight line at the projector's
  // height over the ground divided by tan(pitch), ahead of the projector.
  const double projector_height = 0.13 + params.projector_position.z() - 0.03;
  const double expected_x =
      0.1 + params.projector_position.x() + projector_height / std::tan(params.projector_pitch);
  for (const Eigen::Vector3d& p : frame.points) {
    EXPECT_NEAR(p.z(), 0.03, 1e-12);
    EXPECT_NEAR(p.x(), expected_x, 1e-9);
  }
  // The fan's edge rays are ±fan/2 inside the laser plane.
  const double half_width =
      projector_height * std::tan(0.5 * params.fan_angle) / std::sin(params.projector_pitch);
  EXPECT_NEAR(frame.points.front().y(), -half_width, 1e-9);
  EXPECT_NEAR(frame.points.back().y(), half_width, 1e-9);
}

TEST(StructuredLightSensor, TrunkPoseRotatesTheStripe) {
  const HeightGrid terrain =
      test::planeTerrain(200, 200, 0.005, 0.0, 0.0, 0.0, Eigen::Vector2d(-0.5, 0.0));
  const HeightfieldRaycaster caster(terrain);
  const StructuredLightSensorParams params = quietParams();
  const StructuredLightSensor sensor(params);
  std::mt19937_64 rng(test::kTestSeed);
  SensorFrame frame;
  // Heading +y: the stripe lies across y = x_mount + z / tan(pitch) ahead.
  sensor.scan(caster, trunkAt(0.0, 0.0, 0.10, std::numbers::pi / 2.0), rng, frame);
  ASSERT_EQ(frame.points.size(), 200u);
  const double expected_y = params.projector_position.x() + (0.10 + params.projector_position.z()) /
                                                                std::tan(params.projector_pitch);
  for (const Eigen::Vector3d& p : frame.points)
    EXPECT_NEAR(p.y(), expected_y, 1e-9);
  EXPECT_GT(frame.points.front().x(), 0.1);  // the fan starts on the right: +x when heading +y
  EXPECT_LT(frame.points.back().x(), -0.1);
}

// A wall across the path between the camera and the stripe, low enough for
// the laser (8 cm higher) to pass over it. The mount is set here, not taken
// from the defaults, because the numbers below are worked out for it.
struct OcclusionScene {
  static constexpr double kBoxBack = 0.34;  // last box cell centre [m]
  StructuredLightSensorParams params = [] {
    StructuredLightSensorParams p = quietParams();
    p.projector_position = Eigen::Vector3d(0.12, 0.0, 0.06);
    p.projector_pitch = 32.0 * std::numbers::pi / 180.0;
    p.camera_position = Eigen::Vector3d(0.12, 0.0, -0.02);  // 8 cm under the projector
    return p;
  }();
  static HeightGrid terrain(double box_height) {
    HeightGrid t = test::planeTerrain(160, 160, 0.005, 0.0, 0.0, 0.0, Eigen::Vector2d(0.0, -0.4));
    test::addBox(t, 0.2975, kBoxBack + 0.0025, -0.5, 0.5, box_height);
    return t;
  }
};

TEST(StructuredLightSensor, NothingIsMeasuredWhereTheCameraCannotSee) {
  OcclusionScene scene;
  const StructuredLightSensor sensor(scene.params);
  std::mt19937_64 rng(test::kTestSeed);
  SensorFrame frame;

  // A 1.8 cm wall: the laser (2.25 cm above the ground at the wall's back)
  // passes over it and lights the ground behind, at x = 0.376, but the
  // camera's sight line is only 1.1 cm high there: every point is occluded.
  const HeightGrid tall = OcclusionScene::terrain(0.018);
  const HeightfieldRaycaster tall_caster(tall);
  sensor.scan(tall_caster, trunkAt(0.0, 0.0, 0.10), rng, frame);
  EXPECT_TRUE(frame.points.empty());
  EXPECT_EQ(frame.occluded, 200);
  ASSERT_EQ(frame.lit_points.size(), 200u);
  for (const Eigen::Vector3d& lit : frame.lit_points) {
    EXPECT_NEAR(lit.x(), 0.376, 0.001);
    EXPECT_NEAR(lit.z(), 0.0, 1e-12);
  }

  // A 5 mm wall hides nothing: the same rays are all measured.
  const HeightGrid low = OcclusionScene::terrain(0.005);
  const HeightfieldRaycaster low_caster(low);
  sensor.scan(low_caster, trunkAt(0.0, 0.0, 0.10), rng, frame);
  EXPECT_EQ(frame.points.size(), 200u);
  EXPECT_EQ(frame.occluded, 0);
}

TEST(StructuredLightSensor, ShadowBehindATallBoxStaysEmptyWhileWalking) {
  OcclusionScene scene;
  const StructuredLightSensor sensor(scene.params);
  const double box_height = 0.018;
  const HeightGrid terrain = OcclusionScene::terrain(box_height);
  const HeightfieldRaycaster caster(terrain);
  std::mt19937_64 rng(test::kTestSeed);
  SensorFrame frame;
  int occluded = 0;
  int measured_behind = 0;
  for (int k = 0; k <= 60; ++k) {
    const double trunk_x = -0.06 + 0.002 * k;
    sensor.scan(caster, trunkAt(trunk_x, 0.0, 0.10), rng, frame);
    occluded += frame.occluded;
    for (const Eigen::Vector3d& p : frame.points) {
      if (p.x() <= OcclusionScene::kBoxBack + 0.005) continue;  // on or before the box
      ++measured_behind;
      // Height of the camera's sight line above the box's back edge (y does
      // not matter: the box spans the whole width).
      const Eigen::Vector3d camera = frame.camera_position;
      const double sight_height =
          camera.z() * (p.x() - OcclusionScene::kBoxBack) / (p.x() - camera.x());
      // Tolerance: the sight line is sampled every half cell (1 mm of height here).
      EXPECT_GE(sight_height, box_height - 0.001) << "point at x = " << p.x();
    }
  }
  EXPECT_GT(occluded, 1000);         // the shadow was swept
  EXPECT_GT(measured_behind, 1000);  // and the ground beyond it was seen
}

TEST(StructuredLightSensor, NoiseIsAlongTheRayWithTheModelledSigma) {
  const HeightGrid terrain = flatGround(0.0);
  const HeightfieldRaycaster caster(terrain);
  StructuredLightSensorParams params = quietParams();
  params.noise.sigma_base = 0.002;
  params.noise.sigma_per_range_squared = 0.01;
  const StructuredLightSensor sensor(params);
  std::mt19937_64 rng(test::kTestSeed);
  SensorFrame frame;
  double sum = 0.0;
  double sum_squares = 0.0;
  int count = 0;
  for (int k = 0; k < 20; ++k) {
    sensor.scan(caster, trunkAt(0.05 + 0.01 * k, 0.0, 0.10), rng, frame);
    ASSERT_EQ(frame.points.size(), frame.lit_points.size());  // nothing occluded on flat ground
    const Eigen::Vector3d origin = frame.projector_pose.translation();
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      const Eigen::Vector3d ray = (frame.lit_points[i] - origin).normalized();
      const Eigen::Vector3d offset = frame.points[i] - frame.lit_points[i];
      EXPECT_LT(offset.cross(ray).norm(), 1e-12);
      const double range = (frame.lit_points[i] - frame.camera_position).norm();
      const double normalised = offset.dot(ray) / params.noise.sigma(range);
      sum += normalised;
      sum_squares += normalised * normalised;
      ++count;
    }
  }
  const double mean = sum / count;
  const double sd = std::sqrt(sum_squares / count - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.1);
  EXPECT_NEAR(sd, 1.0, 0.07);
}

TEST(StructuredLightSensor, SameSeedSameFramesOtherSeedOtherFrames) {
  const HeightGrid terrain = flatGround(0.0);
  const HeightfieldRaycaster caster(terrain);
  StructuredLightSensorParams params;  // defaults: noise on
  params.artifact_probability = 0.5;
  const StructuredLightSensor sensor(params);
  std::mt19937_64 a(7), b(7), c(8);
  SensorFrame fa, fb, fc;
  bool any_difference = false;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Isometry3d pose = trunkAt(0.1 + 0.004 * k, 0.0, 0.10);
    sensor.scan(caster, pose, a, fa);
    sensor.scan(caster, pose, b, fb);
    sensor.scan(caster, pose, c, fc);
    ASSERT_EQ(fa.points.size(), fb.points.size());
    ASSERT_FALSE(fa.points.empty());
    ASSERT_FALSE(fc.points.empty());
    for (std::size_t i = 0; i < fa.points.size(); ++i)
      EXPECT_EQ(fa.points[i], fb.points[i]);
    EXPECT_EQ(fa.is_artifact, fb.is_artifact);
    if (fa.points.size() != fc.points.size() || fa.points.front() != fc.points.front()) {
      any_difference = true;
    }
  }
  EXPECT_TRUE(any_difference);
}

TEST(StructuredLightSensor, LightSpotsReplaceAFewStripePoints) {
  const HeightGrid terrain = flatGround(0.0);
  const HeightfieldRaycaster caster(terrain);
  StructuredLightSensorParams params = quietParams();
  params.artifact_probability = 1.0;
  params.artifact_magnitude = 0.1;
  params.artifact_max_points = 4;
  const StructuredLightSensor sensor(params);
  std::mt19937_64 rng(test::kTestSeed);
  SensorFrame frame;
  for (int k = 0; k < 50; ++k) {
    sensor.scan(caster, trunkAt(0.1, 0.0, 0.10), rng, frame);
    ASSERT_EQ(frame.points.size(), 200u);  // replaced, not added
    EXPECT_GE(frame.artifacts, 1);
    EXPECT_LE(frame.artifacts, 4);
    int flagged = 0;
    const Eigen::Vector3d origin = frame.projector_pose.translation();
    for (std::size_t i = 0; i < frame.points.size(); ++i) {
      const double offset = (frame.points[i] - frame.lit_points[i]).norm();
      if (frame.is_artifact[i] != 0) {
        ++flagged;
        EXPECT_GE(offset, 0.05 - 1e-12);
        EXPECT_LE(offset, 0.1 + 1e-12);
        const Eigen::Vector3d ray = (frame.lit_points[i] - origin).normalized();
        EXPECT_LT((frame.points[i] - frame.lit_points[i]).cross(ray).norm(), 1e-12);
      } else {
        EXPECT_EQ(offset, 0.0);
      }
    }
    EXPECT_EQ(flagged, frame.artifacts);
  }

  params.artifact_probability = 0.0;
  const StructuredLightSensor clean(params);
  for (int k = 0; k < 50; ++k) {
    clean.scan(caster, trunkAt(0.1, 0.0, 0.10), rng, frame);
    EXPECT_EQ(frame.artifacts, 0);
  }
}

TEST(StructuredLightSensor, NothingBeyondMaxRange) {
  const HeightGrid terrain = flatGround(0.0);
  const HeightfieldRaycaster caster(terrain);
  StructuredLightSensorParams params = quietParams();
  params.max_range = 0.2;  // the stripe is about 0.3 m away
  const StructuredLightSensor sensor(params);
  std::mt19937_64 rng(test::kTestSeed);
  SensorFrame frame;
  sensor.scan(caster, trunkAt(0.1, 0.0, 0.10), rng, frame);
  EXPECT_TRUE(frame.points.empty());
  EXPECT_TRUE(frame.lit_points.empty());
}

TEST(StructuredLightSensor, RejectsParametersOutOfRange) {
  auto rejects = [](auto change) {
    StructuredLightSensorParams p;
    change(p);
    EXPECT_THROW(StructuredLightSensor{p}, InputError);
  };
  rejects([](auto& p) { p.points_per_stripe = 0; });
  rejects([](auto& p) { p.fan_angle = 4.0; });
  rejects([](auto& p) { p.frame_rate = 0.0; });
  rejects([](auto& p) { p.max_range = -1.0; });
  rejects([](auto& p) { p.noise.sigma_base = -0.001; });
  rejects([](auto& p) { p.artifact_probability = 1.5; });
  rejects([](auto& p) { p.artifact_max_points = 0; });
  rejects([](auto& p) { p.projector_position.x() = std::nan(""); });
  EXPECT_NO_THROW(StructuredLightSensor{StructuredLightSensorParams{}});
}

}  // namespace
}  // namespace foothold
