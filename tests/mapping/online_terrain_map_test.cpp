#include "foothold/mapping/online_terrain_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

// 40 × 40 cells of 5 mm, centred at the origin.
ElevationMapParams smallWindow() {
  ElevationMapParams p;
  p.size = {0.2, 0.2};
  return p;
}

// A 1 × 0.4 m area, its cell (0, 0) centred at (−0.3, −0.2).
GridGeometry area() {
  GridGeometry g;
  g.rows = 80;
  g.cols = 200;
  g.resolution = 0.005;
  g.origin = {-0.3, -0.2};
  return g;
}

bool sameValue(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

TEST(ElevationMapContact, TheCellUnderTheFootTakesTheContactHeightAtFullCertainty) {
  ElevationMap map(smallWindow(), Eigen::Vector2d::Zero());
  const Eigen::Vector3d on_sensor(0.0, 0.0, 0.02);
  map.integrate(std::span<const Eigen::Vector3d>(&on_sensor, 1), Eigen::Vector3d(0, 0, 0.3));
  ASSERT_EQ(map.at({0.0, 0.0}).certainty, 1);

  // A footprint just over 1 cm at 5 mm cells: the contact cell and the 12
  // cells whose centres lie within 2 cells of it.
  const int written = map.integrateContact({0.0, 0.0, 0.031}, 0.0101);
  const MapCellState under = map.at({0.0, 0.0});
  EXPECT_DOUBLE_EQ(under.height, 0.031);
  EXPECT_EQ(under.certainty, map.params().max_certainty);
  EXPECT_FALSE(under.inferred);
  // Cells with centres at distance ≤ 1 cm: offsets (±1,0),(0,±1),(±1,±1),(±2,0),(0,±2).
  EXPECT_EQ(written, 1 + 12);
  const MapCellState beside = map.at({0.005, 0.005});
  EXPECT_DOUBLE_EQ(beside.height, 0.031);
  EXPECT_EQ(beside.certainty, 0);
  EXPECT_TRUE(beside.inferred);
  EXPECT_TRUE(map.at({0.010, 0.0}).inferred);
  EXPECT_FALSE(map.at({0.010, 0.005}).known());  // 1.118 cm away
}

TEST(ElevationMapContact, MeasuredCellsAroundTheFootKeepTheirHeight) {
  ElevationMap map(smallWindow(), Eigen::Vector2d::Zero());
  const Eigen::Vector3d measured(0.005, 0.0, -0.01);
  map.integrate(std::span<const Eigen::Vector3d>(&measured, 1), Eigen::Vector3d(0, 0, 0.3));
  map.integrateContact({0.0, 0.0, 0.0}, 0.01);
  EXPECT_DOUBLE_EQ(map.at({0.005, 0.0}).height, -0.01);
  EXPECT_EQ(map.at({0.005, 0.0}).certainty, 1);
  // A second contact on an inferred cell makes it certain.
  map.integrateContact({0.0, 0.005, 0.002}, 0.0);
  EXPECT_EQ(map.at({0.0, 0.005}).certainty, map.params().max_certainty);
  EXPECT_DOUBLE_EQ(map.at({0.0, 0.005}).height, 0.002);
}

TEST(ElevationMapContact, OutsideTheWindowNothingIsWrittenAndBadInputIsRefused) {
  ElevationMap map(smallWindow(), Eigen::Vector2d::Zero());
  EXPECT_EQ(map.integrateContact({1.0, 0.0, 0.0}, 0.01), 0);
  EXPECT_THROW(map.integrateContact({std::nan(""), 0.0, 0.0}, 0.01), InputError);
  EXPECT_THROW(map.integrateContact({0.0, 0.0, 0.0}, -0.01), InputError);
  EXPECT_THROW(map.integrateContact({0.0, 0.0, 0.0}, INFINITY), InputError);
}

// The region-limited refresh gives exactly the snapshot that merging the
// whole window after every frame gives, and coefficient heights equal to
// smoothing that whole merge (when the map's parameters ask for it), while
// the window scrolls.
void expectRefreshEqualsAFullMerge(CoefficientSmoothing smoothing) {
  ElevationMapParams params = smallWindow();
  params.coefficient_smoothing = smoothing;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> offset(-0.08, 0.08), noise(-0.003, 0.003);
  OnlineTerrainMap online(params, area(), Eigen::Vector2d::Zero());
  ElevationMap reference(params, Eigen::Vector2d::Zero(), area().origin);
  MapSnapshot full(area());
  HeightGrid smoothed(area(), std::nan(""));
  std::vector<Eigen::Vector3d> points;
  for (int frame = 0; frame < 60; ++frame) {
    const Eigen::Vector2d robot(-0.1 + 0.01 * frame, 0.02 * std::sin(0.3 * frame));
    points.clear();
    for (int k = 0; k < 300; ++k) {
      const double x = robot.x() + offset(rng);
      const double y = robot.y() + offset(rng);
      points.emplace_back(x, y, 0.03 * std::sin(20.0 * x) + (k % 50 == 0 ? 0.1 : noise(rng)));
    }
    const Eigen::Vector3d camera(robot.x(), robot.y(), 0.3);
    online.integrateFrame(points, camera, robot);
    reference.moveTo(robot);
    reference.integrate(points, camera);
    if (frame % 7 == 3) {
      const Eigen::Vector3d foot(robot.x() + 0.02, robot.y() - 0.03, 0.01);
      online.integrateFootContact(foot, 0.011);
      reference.integrateContact(foot, 0.011);
    }
    if (frame % 3 != 0) continue;  // refresh lazily, as a planner does
    EXPECT_TRUE(online.stale());
    online.refresh();
    EXPECT_FALSE(online.stale());
    reference.mergeKnownInto(full);
    const HeightGrid* expected_height = &full.height;
    if (smoothing == CoefficientSmoothing::kBinomial3) {
      smoothHeightsBinomial3(full.height, smoothed, {0, area().rows - 1, 0, area().cols - 1});
      expected_height = &smoothed;
    }
    const auto h = online.coefficientHeight().values();
    const auto raw = online.height().values();
    const auto c = online.certainty().values();
    const auto f = online.inferred().values();
    const auto hr = expected_height->values();
    const auto rawr = full.height.values();
    const auto cr = full.certainty.values();
    const auto fr = full.inferred.values();
    int differing = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (!sameValue(h[i], hr[i]) || !sameValue(raw[i], rawr[i]) || c[i] != cr[i] || f[i] != fr[i])
        ++differing;
    }
    ASSERT_EQ(differing, 0) << "frame " << frame;
  }
  int known = 0;
  int smoothed_cells = 0;
  for (std::size_t i = 0; i < online.height().values().size(); ++i) {
    const double v = online.coefficientHeight().values()[i];
    known += std::isnan(v) ? 0 : 1;
    smoothed_cells += !std::isnan(v) && v != online.height().values()[i] ? 1 : 0;
  }
  EXPECT_GT(known, 3000);  // the scrolling window mapped more than its own 1600 cells
  if (smoothing == CoefficientSmoothing::kNone) {
    EXPECT_EQ(smoothed_cells, 0);
  } else {
    EXPECT_GT(smoothed_cells, known / 2);  // the test sees the smoothing at work
  }
}

TEST(OnlineTerrainMap, RefreshEqualsAFullMergeAfterEveryFrame) {
  expectRefreshEqualsAFullMerge(CoefficientSmoothing::kNone);
}

TEST(OnlineTerrainMap, SmoothedRefreshEqualsSmoothingAFullMergeAfterEveryFrame) {
  expectRefreshEqualsAFullMerge(CoefficientSmoothing::kBinomial3);
}

TEST(OnlineTerrainMap, AnEmptyAreaIsRefused) {
  GridGeometry empty;
  empty.resolution = 0.005;
  EXPECT_THROW(OnlineTerrainMap(smallWindow(), empty, Eigen::Vector2d::Zero()), InputError);
}

}  // namespace
}  // namespace foothold
