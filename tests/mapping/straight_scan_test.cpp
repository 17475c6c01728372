#include "foothold/mapping/straight_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "foothold/core/error.hpp"
#include "mapping/test_terrains.hpp"

namespace foothold {
namespace {

constexpr double kBoxHeight = 0.05;  // [m]

// 0.9 m × 0.4 m of flat ground at 5 mm with a 10 × 10 cm box, 5 cm high, on
// the path; box cells are those with centres in [0.55, 0.65] × [−0.05, 0.05].
HeightGrid boxTerrain() {
  HeightGrid t = test::planeTerrain(81, 180, 0.005, 0.0, 0.0, 0.0, Eigen::Vector2d(0.0, -0.2));
  test::addBox(t, 0.5475, 0.6525, -0.0525, 0.0525, kBoxHeight);
  return t;
}

StraightScanOptions fastWalk(const HeightGrid& terrain) {
  StraightScanOptions o = defaultStraightScan(terrain.geometry());
  o.speed = 0.1;  // fewer frames keep the test quick; still < 1 cell per frame
  o.seed = test::kTestSeed;
  return o;
}

// Mean of the known map heights over cells whose centres lie in the rectangle.
double meanHeight(const HeightGrid& map, double x0, double x1, double y0, double y1, int& count) {
  double sum = 0.0;
  count = 0;
  for (int i = 0; i < map.rows(); ++i) {
    for (int j = 0; j < map.cols(); ++j) {
      const Eigen::Vector2d c = cellCentre(map.geometry(), {i, j});
      if (c.x() < x0 || c.x() > x1 || c.y() < y0 || c.y() > y1 || std::isnan(map(i, j))) continue;
      sum += map(i, j);
      ++count;
    }
  }
  return count == 0 ? std::nan("") : sum / count;
}

TEST(StraightScan, DefaultPathRunsAlongTheCentreLine) {
  const HeightGrid terrain = boxTerrain();
  const StraightScanOptions o = defaultStraightScan(terrain.geometry());
  EXPECT_NEAR(o.start.x(), 0.05, 1e-12);
  EXPECT_NEAR(o.end.x(), 0.895 - 0.05, 1e-12);
  EXPECT_NEAR(o.start.y(), 0.0, 1e-12);
  EXPECT_NEAR(o.end.y(), 0.0, 1e-12);
}

// The paper's accuracy claim: mapping objects of known size, the error stays
// below 10 % of the object's height.
TEST(StraightScan, BoxHeightIsMeasuredWithinTenPercent) {
  const HeightGrid terrain = boxTerrain();
  const StructuredLightSensor sensor{StructuredLightSensorParams{}};  // noise and artifacts on
  StraightScanOptions walk = fastWalk(terrain);
  walk.end.x() = 0.45;  // the stripe on the box top, 0.24 m ahead of the trunk, is past it
  const StraightScanResult run = runStraightScan(terrain, sensor, ElevationMapParams{}, walk);

  // Box top away from its edges (two cells in), and ground in front of the box.
  int top_cells = 0;
  int ground_cells = 0;
  const double top = meanHeight(run.map.height, 0.56, 0.64, -0.04, 0.04, top_cells);
  const double ground = meanHeight(run.map.height, 0.45, 0.53, -0.04, 0.04, ground_cells);
  ASSERT_GT(top_cells, 250);
  ASSERT_GT(ground_cells, 250);
  EXPECT_NEAR(top - ground, kBoxHeight, 0.1 * kBoxHeight);

  // Worst single cell on the top.
  double worst = 0.0;
  for (int i = 0; i < terrain.rows(); ++i) {
    for (int j = 0; j < terrain.cols(); ++j) {
      const Eigen::Vector2d c = cellCentre(terrain.geometry(), {i, j});
      if (c.x() < 0.56 || c.x() > 0.64 || std::abs(c.y()) > 0.04) continue;
      if (!std::isnan(run.map.height(i, j))) {
        worst = std::max(worst, std::abs(run.map.height(i, j) - kBoxHeight));
      }
    }
  }
  EXPECT_LT(worst, 0.1 * kBoxHeight);
}

TEST(StraightScan, NoiseFreeFlatTerrainIsExact) {
  const HeightGrid terrain = test::planeTerrain(60, 140, 0.005, 0.0, 0.0, 0.02);
  StructuredLightSensorParams quiet;
  quiet.noise = RangeNoiseModel{0.0, 0.0};
  quiet.artifact_probability = 0.0;
  const StructuredLightSensor sensor(quiet);
  const StraightScanResult run =
      runStraightScan(terrain, sensor, ElevationMapParams{}, fastWalk(terrain));
  const StraightScanSummary& s = run.summary;
  EXPECT_GT(s.swept_cells, 1000u);
  EXPECT_DOUBLE_EQ(s.known_fraction, 1.0);
  EXPECT_LT(s.errors.max_error, 1e-12);
  EXPECT_EQ(s.artifacts_injected, 0u);
  EXPECT_EQ(s.occluded, 0u);
}

TEST(StraightScan, CasRemovesArtifactsThatSurviveWithoutIt) {
  const HeightGrid terrain = test::planeTerrain(60, 140, 0.005, 0.05, 0.0, 0.0);
  StructuredLightSensorParams params;
  params.artifact_probability = 0.5;
  const StructuredLightSensor sensor(params);
  ElevationMapParams cas;
  ElevationMapParams none;
  none.filter = MapFilter::kNone;
  const StraightScanResult with = runStraightScan(terrain, sensor, cas, fastWalk(terrain));
  const StraightScanResult without = runStraightScan(terrain, sensor, none, fastWalk(terrain));
  // Same seed, same frames: the same artifacts were injected.
  EXPECT_EQ(with.summary.artifacts_injected, without.summary.artifacts_injected);
  EXPECT_GT(with.summary.artifact_cells, 20u);
  // Inside the swept area CAS removes (nearly) all of them, the plain mean
  // keeps many; outside it (spots thrown ahead of the first stripe) no
  // measurement ever contradicts them, with either filter.
  const std::size_t cas_swept =
      with.summary.artifacts_surviving - with.summary.artifacts_surviving_unswept;
  const std::size_t plain_swept =
      without.summary.artifacts_surviving - without.summary.artifacts_surviving_unswept;
  EXPECT_GT(plain_swept, 8u);
  EXPECT_LE(cas_swept * 8, plain_swept);
  EXPECT_LE(with.summary.artifacts_surviving, without.summary.artifacts_surviving);
  EXPECT_LT(with.summary.errors.rms_error, without.summary.errors.rms_error);
  EXPECT_EQ(without.summary.holes_filled, 0u);
}

TEST(StraightScan, SameSeedSameMap) {
  const HeightGrid terrain = boxTerrain();
  const StructuredLightSensor sensor{StructuredLightSensorParams{}};
  StraightScanOptions o = fastWalk(terrain);
  o.end.x() = 0.3;  // short run: the stripe just crosses the box
  const StraightScanResult a = runStraightScan(terrain, sensor, ElevationMapParams{}, o);
  const StraightScanResult b = runStraightScan(terrain, sensor, ElevationMapParams{}, o);
  o.seed += 1;
  const StraightScanResult c = runStraightScan(terrain, sensor, ElevationMapParams{}, o);
  const auto bytes = a.map.height.values().size_bytes();
  EXPECT_EQ(std::memcmp(a.map.height.values().data(), b.map.height.values().data(), bytes), 0);
  EXPECT_NE(std::memcmp(a.map.height.values().data(), c.map.height.values().data(), bytes), 0);
}

TEST(StraightScan, RejectsBadOptions) {
  const HeightGrid terrain = boxTerrain();
  const StructuredLightSensor sensor{StructuredLightSensorParams{}};
  StraightScanOptions o = fastWalk(terrain);
  o.speed = 0.0;
  EXPECT_THROW((void)runStraightScan(terrain, sensor, ElevationMapParams{}, o), InputError);
  o = fastWalk(terrain);
  o.end = o.start;
  EXPECT_THROW((void)runStraightScan(terrain, sensor, ElevationMapParams{}, o), InputError);
  o = fastWalk(terrain);
  o.speed = 1e-9;  // 10¹¹ frames
  EXPECT_THROW((void)runStraightScan(terrain, sensor, ElevationMapParams{}, o), InputError);
}

}  // namespace
}  // namespace foothold
