#include "foothold/mapping/elevation_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "foothold/core/error.hpp"
#include "mapping/test_terrains.hpp"

namespace foothold {
namespace {

const Eigen::Vector3d kSensor(0.0, 0.0, 0.3);  // camera 30 cm above the map centre [m]

// 40 × 40 cells of 5 mm around the origin: cell centres −0.1 … 0.095 m.
ElevationMapParams smallMap(MapFilter filter = MapFilter::kCas) {
  ElevationMapParams p;
  p.size = {0.2, 0.2};
  p.filter = filter;
  return p;
}

using Surface = std::function<double(const Eigen::Vector2d&)>;
using Skip = std::function<bool(int row, int col)>;

// One point at the centre of every window cell (row, col) not skipped.
std::vector<Eigen::Vector3d> cellPoints(const ElevationMap& map, const Surface& z,
                                        const Skip& skip = nullptr) {
  const GridGeometry g = map.windowGeometry();
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      if (skip && skip(i, j)) continue;
      const Eigen::Vector2d c = cellCentre(g, {i, j});
      points.emplace_back(c.x(), c.y(), z(c));
    }
  }
  return points;
}

Eigen::Vector2d windowCell(const ElevationMap& map, int row, int col) {
  return cellCentre(map.windowGeometry(), {row, col});
}

void integrateOne(ElevationMap& map, const Eigen::Vector2d& xy, double z) {
  const Eigen::Vector3d point(xy.x(), xy.y(), z);
  map.integrate(std::span<const Eigen::Vector3d>(&point, 1), kSensor);
}

TEST(ElevationMap, FirstMeasurementSetsHeightAndCertainty) {
  ElevationMap map(smallMap(), Eigen::Vector2d::Zero());
  EXPECT_FALSE(map.at({0.01, 0.02}).known());
  integrateOne(map, {0.01, 0.02}, 0.05);
  const MapCellState cell = map.at({0.01, 0.02});
  EXPECT_DOUBLE_EQ(cell.height, 0.05);
  EXPECT_EQ(cell.certainty, 1);
  EXPECT_FALSE(cell.inferred);
  EXPECT_FALSE(map.at({0.015, 0.02}).known());
}

TEST(ElevationMap, ConsistentMeasurementsAverageAndRaiseCertainty) {
  ElevationMapParams params = smallMap();
  params.max_certainty = 4;
  ElevationMap map(params, Eigen::Vector2d::Zero());
  const Eigen::Vector2d xy(0.0, 0.0);
  integrateOne(map, xy, 0.010);
  integrateOne(map, xy, 0.012);
  EXPECT_NEAR(map.at(xy).height, 0.011, 1e-15);
  EXPECT_EQ(map.at(xy).certainty, 2);
  integrateOne(map, xy, 0.014);
  EXPECT_NEAR(map.at(xy).height, 0.012, 1e-15);
  EXPECT_EQ(map.at(xy).certainty, 3);
  for (int k = 0; k < 5; ++k)
    integrateOne(map, xy, 0.012);
  EXPECT_EQ(map.at(xy).certainty, 4);  // capped
}

TEST(ElevationMap, InconsistentMeasurementsLowerCertaintyUntilTheyReplace) {
  ElevationMap map(smallMap(), Eigen::Vector2d::Zero());
  const Eigen::Vector2d xy(0.02, -0.03);
  for (int k = 0; k < 3; ++k)
    integrateOne(map, xy, 0.0);
  ASSERT_EQ(map.at(xy).certainty, 3);
  integrateOne(map, xy, 0.1);
  EXPECT_EQ(map.at(xy).certainty, 2);
  EXPECT_EQ(map.at(xy).height, 0.0);
  integrateOne(map, xy, 0.1);
  EXPECT_EQ(map.at(xy).certainty, 1);
  EXPECT_EQ(map.at(xy).height, 0.0);
  integrateOne(map, xy, 0.1);  // certainty reaches 0: the new value takes over
  EXPECT_EQ(map.at(xy).certainty, 1);
  EXPECT_EQ(map.at(xy).height, 0.1);
}

TEST(ElevationMap, GateWidensWithRange) {
  ElevationMapParams params = smallMap();
  params.pose_sigma_position = 0.0;
  params.pose_sigma_angle = 0.0;
  params.gate_margin = 0.0;
  // σ(r) = 0.5 mm + 0.015 r²: gate 1.95 mm at 0.1 m, 46.5 mm at 1 m.
  const Eigen::Vector2d xy(0.0, 0.0);
  const Eigen::Vector3d point(0.0, 0.0, 0.004);
  for (const double range : {0.1, 1.0}) {
    ElevationMap map(params, Eigen::Vector2d::Zero());
    integrateOne(map, xy, 0.0);
    map.integrate(std::span<const Eigen::Vector3d>(&point, 1), Eigen::Vector3d(0.0, 0.0, range));
    if (range < 0.5) {
      EXPECT_EQ(map.at(xy).height, 0.004);  // outside the gate: replaced
      EXPECT_EQ(map.at(xy).certainty, 1);
    } else {
      EXPECT_NEAR(map.at(xy).height, 0.002, 1e-15);  // inside: averaged
      EXPECT_EQ(map.at(xy).certainty, 2);
    }
  }
}

TEST(ElevationMap, NoFilterKeepsThePlainMean) {
  ElevationMap map(smallMap(MapFilter::kNone), Eigen::Vector2d::Zero());
  const Eigen::Vector2d xy(0.0, 0.0);
  for (const double z : {0.0, 0.1, 0.2})
    integrateOne(map, xy, z);
  EXPECT_NEAR(map.at(xy).height, 0.1, 1e-15);
  EXPECT_EQ(map.at(xy).certainty, 3);
}

TEST(ElevationMap, ConsistentSurfaceKeepsItsHeightWithinTheNoise) {
  ElevationMap map(smallMap(), Eigen::Vector2d::Zero());
  const Surface plane = [](const Eigen::Vector2d& p) { return 0.1 * p.x() - 0.05 * p.y() + 0.02; };
  const double sigma = 0.001;
  std::mt19937_64 rng(test::kTestSeed);
  std::normal_distribution<double> noise(0.0, sigma);
  int corrected = 0;
  int filled = 0;
  for (int scan = 0; scan < 40; ++scan) {
    std::vector<Eigen::Vector3d> points = cellPoints(map, plane);
    for (Eigen::Vector3d& p : points)
      p.z() += noise(rng);
    const IntegrationStats stats = map.integrate(points, kSensor);
    corrected += stats.artifacts_corrected;
    filled += stats.holes_filled;
  }
  EXPECT_EQ(corrected, 0);
  EXPECT_EQ(filled, 0);
  const GridGeometry g = map.windowGeometry();
  double bias = 0.0;
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d c = cellCentre(g, {i, j});
      const MapCellState cell = map.at(c);
      // With the certainty cap at 15 the estimate is a running mean of
      // weight 1/16: its σ is about σ/√31 ≈ 0.18 mm; 1 mm is > 5 of those.
      EXPECT_NEAR(cell.height, plane(c), sigma);
      EXPECT_EQ(cell.certainty, 15);
      bias += cell.height - plane(c);
    }
  }
  EXPECT_LT(std::abs(bias / (g.rows * g.cols)), 0.1 * sigma);
}

TEST(ElevationMap, InjectedSpikesAreRemovedByCas) {
  const Surface flat = [](const Eigen::Vector2d&) { return 0.01; };
  // Isolated spikes and one pair of neighbours, in cells seen for the first time.
  const std::vector<CellIndex> spikes = {{5, 5}, {12, 30}, {20, 20}, {21, 20}, {33, 8}, {30, 35}};
  auto isSpike = [&](const Eigen::Vector2d& c, const ElevationMap& map) {
    for (const CellIndex s : spikes) {
      if ((windowCell(map, s.row, s.col) - c).norm() < 1e-9) return true;
    }
    return false;
  };
  for (const MapFilter filter : {MapFilter::kCas, MapFilter::kNone}) {
    ElevationMap map(smallMap(filter), Eigen::Vector2d::Zero());
    const Surface spiky = [&](const Eigen::Vector2d& c) { return isSpike(c, map) ? 0.06 : 0.01; };
    const IntegrationStats stats = map.integrate(cellPoints(map, spiky), kSensor);
    for (const CellIndex s : spikes) {
      const double h = map.at(windowCell(map, s.row, s.col)).height;
      if (filter == MapFilter::kCas) {
        EXPECT_NEAR(h, 0.01, 1e-12) << "spike at " << s.row << ", " << s.col;
      } else {
        EXPECT_NEAR(h, 0.06, 1e-12);  // without the spatial pass the spike stays
      }
    }
    EXPECT_EQ(stats.artifacts_corrected, filter == MapFilter::kCas ? 6 : 0);

    // Spikes into well-known cells are outside the gate: the height holds
    // and only the certainty drops.
    for (int k = 0; k < 4; ++k)
      map.integrate(cellPoints(map, flat), kSensor);
    std::vector<Eigen::Vector3d> late;
    for (const CellIndex s : spikes) {
      const Eigen::Vector2d c = windowCell(map, s.row, s.col);
      late.emplace_back(c.x(), c.y(), 0.06);
    }
    map.integrate(late, kSensor);
    const MapCellState cell = map.at(windowCell(map, 5, 5));
    if (filter == MapFilter::kCas) {
      EXPECT_NEAR(cell.height, 0.01, 1e-12);
      EXPECT_EQ(cell.certainty, 4);
    } else {
      EXPECT_GT(cell.height, 0.015);
    }
  }
}

TEST(ElevationMap, SmallHolesAreFilledAndMarkedInferred) {
  const Surface plane = [](const Eigen::Vector2d& p) { return 0.2 * p.x() + 0.03; };
  const Skip holes = [](int row, int col) {
    const bool single = row == 10 && col == 10;
    const bool line = row == 25 && col >= 5 && col <= 9;
    const bool big = row >= 28 && row <= 33 && col >= 28 && col <= 33;
    return single || line || big;
  };
  ElevationMap map(smallMap(), Eigen::Vector2d::Zero());
  const IntegrationStats stats = map.integrate(cellPoints(map, plane, holes), kSensor);

  const Eigen::Vector2d single = windowCell(map, 10, 10);
  const MapCellState filled = map.at(single);
  EXPECT_TRUE(filled.inferred);
  EXPECT_EQ(filled.certainty, 0);
  // The median of a plane's symmetric neighbours is the plane itself.
  EXPECT_NEAR(filled.height, plane(single), 1e-12);
  for (int col = 5; col <= 9; ++col) {
    const Eigen::Vector2d c = windowCell(map, 25, col);
    EXPECT_TRUE(map.at(c).inferred);
    EXPECT_NEAR(map.at(c).height, plane(c), 1e-12);
  }
  // The middle of the 6 × 6 hole has no measured neighbours; only its four
  // corners have enough (5 of 8).
  EXPECT_FALSE(map.at(windowCell(map, 30, 30)).known());
  EXPECT_FALSE(map.at(windowCell(map, 28, 30)).known());
  EXPECT_TRUE(map.at(windowCell(map, 28, 28)).inferred);
  EXPECT_EQ(stats.holes_filled, 1 + 5 + 4);

  // A measurement in an inferred cell replaces the guess.
  const double measured = plane(single) + 0.005;
  integrateOne(map, single, measured);
  EXPECT_EQ(map.at(single).height, measured);
  EXPECT_EQ(map.at(single).certainty, 1);
  EXPECT_FALSE(map.at(single).inferred);

  // Without the CAS filter holes stay holes.
  ElevationMap plain(smallMap(MapFilter::kNone), Eigen::Vector2d::Zero());
  EXPECT_EQ(plain.integrate(cellPoints(plain, plane, holes), kSensor).holes_filled, 0);
  EXPECT_FALSE(plain.at(single).known());
}

// A world function sampled into the map; every lattice cell has its own value.
double worldSurface(const Eigen::Vector2d& p) {
  return 0.3 * p.x() + 0.7 * p.y();
}

GridGeometry fixedWorldGrid() {
  GridGeometry g;
  g.rows = 121;
  g.cols = 121;
  g.resolution = 0.005;
  g.origin = {-0.3, -0.3};
  return g;
}

TEST(ElevationMap, ScrollingPreservesWorldAlignedContent) {
  ElevationMap map(smallMap(), Eigen::Vector2d::Zero());
  map.integrate(cellPoints(map, worldSurface), kSensor);
  const MapSnapshot before = map.snapshot(fixedWorldGrid());

  // 3 cells along +x, 2 along −y.
  EXPECT_TRUE(map.moveTo({0.015, -0.01}));
  EXPECT_NEAR((map.windowGeometry().origin - Eigen::Vector2d(-0.085, -0.11)).norm(), 0.0, 1e-12);
  const MapSnapshot after = map.snapshot(fixedWorldGrid());

  std::size_t kept = 0;
  std::size_t lost = 0;
  const GridGeometry world = fixedWorldGrid();
  for (int i = 0; i < world.rows; ++i) {
    for (int j = 0; j < world.cols; ++j) {
      const Eigen::Vector2d c = cellCentre(world, {i, j});
      const bool in_new_window =
          c.x() > -0.0875 && c.x() < 0.1125 && c.y() > -0.1125 && c.y() < 0.0875;
      if (std::isnan(after.height(i, j))) {
        if (!std::isnan(before.height(i, j))) ++lost;
        continue;
      }
      ++kept;
      EXPECT_TRUE(in_new_window);
      EXPECT_EQ(after.height(i, j), before.height(i, j));
      EXPECT_EQ(after.certainty(i, j), before.certainty(i, j));
    }
  }
  EXPECT_EQ(kept, 37u * 38u);
  EXPECT_EQ(lost, 40u * 40u - 37u * 38u);

  // The cells that entered are unknown, and new data lands where it belongs.
  EXPECT_FALSE(map.at({0.105, 0.0}).known());
  EXPECT_FALSE(map.at({0.0, -0.105}).known());
  map.integrate(cellPoints(map, worldSurface), kSensor);
  const GridGeometry g = map.windowGeometry();
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d c = cellCentre(g, {i, j});
      EXPECT_NEAR(map.at(c).height, worldSurface(c), 1e-12);
    }
  }

  // Moving back does not resurrect what was cleared; a jump past the whole
  // window clears everything.
  map.moveTo(Eigen::Vector2d::Zero());
  EXPECT_FALSE(map.at({-0.1, 0.0}).known());
  EXPECT_TRUE(map.at({0.0, 0.0}).known());
  EXPECT_FALSE(map.moveTo({0.001, -0.001}));  // same centre cell: no move
  const int used_before_jump = map.totals().points_used;
  map.moveTo({5.0, 5.0});
  EXPECT_FALSE(map.at({5.0, 5.0}).known());
  EXPECT_EQ(map.totals().points_used, used_before_jump);  // a jump forgets cells, not totals
  EXPECT_EQ(map.snapshot().height.values().size(), 1600u);
}

TEST(ElevationMap, RandomWalkKeepsEveryCellWorldAligned) {
  ElevationMap map(smallMap(), Eigen::Vector2d(-0.37, 0.21));
  std::mt19937_64 rng(test::kTestSeed);
  std::uniform_real_distribution<double> step(-0.04, 0.04);
  Eigen::Vector2d centre(-0.37, 0.21);
  for (int k = 0; k < 60; ++k) {
    centre += Eigen::Vector2d(step(rng), step(rng));
    map.moveTo(centre);
    // Feed only a band of the window so that old content must survive the moves.
    const Skip band = [k](int row, int) { return row % 3 != k % 3; };
    map.integrate(cellPoints(map, worldSurface, band), kSensor);
  }
  const GridGeometry g = map.windowGeometry();
  int known = 0;
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d c = cellCentre(g, {i, j});
      const MapCellState cell = map.at(c);
      // Inferred cells on the window's edge are medians of one-sided
      // neighbourhoods, not samples: only measured cells must be exact.
      if (cell.certainty == 0) continue;
      ++known;
      EXPECT_NEAR(cell.height, worldSurface(c), 1e-9) << "cell " << i << ", " << j;
    }
  }
  EXPECT_GT(known, 800);
}

TEST(ElevationMap, PointsOutsideTheWindowAreIgnored) {
  ElevationMap map(smallMap(), Eigen::Vector2d::Zero());
  const std::vector<Eigen::Vector3d> points = {
      {0.0, 0.0, 0.01}, {0.2, 0.0, 0.01}, {0.0, -0.11, 0.01}, {0.0, 0.0, std::nan("")}};
  const IntegrationStats stats = map.integrate(points, kSensor);
  EXPECT_EQ(stats.points_used, 1);
  EXPECT_EQ(stats.points_outside, 3);
  EXPECT_EQ(map.at({0.0, 0.0}).height, 0.01);
}

TEST(ElevationMap, SnapshotOfTheWindowMatchesQueries) {
  ElevationMap map(smallMap(), Eigen::Vector2d(1.0, -2.0), Eigen::Vector2d(0.0025, 0.0));
  map.integrate(cellPoints(map, worldSurface), kSensor);
  const MapSnapshot window = map.snapshot();
  const GridGeometry& g = window.height.geometry();
  EXPECT_EQ(g.rows, 40);
  EXPECT_EQ(g.cols, 40);
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d c = cellCentre(g, {i, j});
      EXPECT_EQ(window.height(i, j), map.at(c).height);
      EXPECT_EQ(window.certainty(i, j), 1);
    }
  }
  MapSnapshot mismatched(g);
  mismatched.certainty = Grid<std::uint8_t>(fixedWorldGrid(), 0);
  EXPECT_THROW(map.snapshotInto(mismatched), InputError);
}

TEST(ElevationMap, MergeWritesOnlyKnownCellsInsideTheRegion) {
  ElevationMap map(smallMap(), Eigen::Vector2d::Zero());
  const Skip left_half_only = [](int, int col) { return col >= 20; };
  map.integrate(cellPoints(map, worldSurface, left_half_only), kSensor);
  MapSnapshot target(fixedWorldGrid());
  target.height.fill(7.0);  // stands for what an earlier merge wrote
  const Eigen::AlignedBox2d region(Eigen::Vector2d(-0.0525, -0.2), Eigen::Vector2d(0.2, 0.2));
  map.mergeKnownInto(target, region);
  const GridGeometry world = fixedWorldGrid();
  int written = 0;
  for (int i = 0; i < world.rows; ++i) {
    for (int j = 0; j < world.cols; ++j) {
      const Eigen::Vector2d c = cellCentre(world, {i, j});
      const MapCellState cell = map.at(c);
      const bool in_region = c.x() >= -0.0525 && c.x() <= 0.2 && c.y() >= -0.2 && c.y() <= 0.2;
      if (in_region && cell.known()) {
        EXPECT_EQ(target.height(i, j), cell.height);
        ++written;
      } else {
        EXPECT_EQ(target.height(i, j), 7.0);  // unknown in the map or outside the region
      }
    }
  }
  // Known columns −0.05 … −0.005 (10) of 40 rows.
  EXPECT_EQ(written, 10 * 40);
}

TEST(ElevationMap, RejectsBadParameters) {
  auto rejects = [](auto change) {
    ElevationMapParams p;
    change(p);
    EXPECT_THROW(ElevationMap(p, Eigen::Vector2d::Zero()), InputError);
  };
  rejects([](auto& p) { p.size = {0.0, 1.0}; });
  rejects([](auto& p) { p.resolution = 0.0; });
  rejects([](auto& p) { p.size = {1000.0, 1000.0}; });  // 4e10 cells
  rejects([](auto& p) { p.max_certainty = 0; });
  rejects([](auto& p) { p.max_certainty = 300; });
  rejects([](auto& p) { p.gate_sigmas = -1.0; });
  rejects([](auto& p) { p.artifact_threshold = 0.0; });
  rejects([](auto& p) { p.neighbourhood_radius = 3; });
  rejects([](auto& p) { p.fill_min_neighbours = 9; });
  ElevationMap map(ElevationMapParams{}, Eigen::Vector2d::Zero());
  EXPECT_THROW(map.moveTo({std::nan(""), 0.0}), InputError);
  EXPECT_THROW(map.moveTo({1e12, 0.0}), InputError);
}

}  // namespace
}  // namespace foothold
