#include "foothold/features/terrain_descriptors.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "foothold/core/error.hpp"
#include "foothold/features/terrain_coefficients.hpp"
#include "support/analytic_map.hpp"

namespace foothold {
namespace {

constexpr unsigned kSeed = 20100503;
constexpr double kTol = 1e-12;  // [m] and [rad]
// The plane's RMS residual comes from the window moments (Σd² minus the part
// the plane explains), which cancel on a plane: ~1e-11 m of rounding.
constexpr double kRmsTol = 1e-10;  // [m]
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRes = 0.005;

using D = Descriptor;

double get(const DescriptorVector& v, D d) {
  return v[static_cast<std::size_t>(d)];
}

HeightGrid makeMap(int rows, int cols, const std::function<double(double, double)>& height,
                   double resolution = kRes, Eigen::Vector2d origin = {0.1, -0.2}) {
  return test_support::analyticMap(rows, cols, resolution, origin, height);
}

/// Mean of |a·dx + b·dy| over the other cells of the (2h+1)² block, by
/// enumeration: K2's closed form on a plane.
double planeK2(double a, double b, int h) {
  double s = 0.0;
  int n = 0;
  for (int di = -h; di <= h; ++di) {
    for (int dj = -h; dj <= h; ++dj) {
      if (di == 0 && dj == 0) continue;
      s += std::fabs(a * dj * kRes + b * di * kRes);
      ++n;
    }
  }
  return s / n;
}

/// Largest a·dx + b·dy over the offsets of the disc of `radius`.
double planeMaxOverDisc(double a, double b, double radius) {
  const int r = static_cast<int>(std::floor(radius / kRes + 1e-9));
  double best = 0.0;
  for (int di = -r; di <= r; ++di) {
    for (int dj = -r; dj <= r; ++dj) {
      if ((di * di + dj * dj) * kRes * kRes > radius * radius * (1 + 1e-9)) continue;
      best = std::max(best, a * dj * kRes + b * di * kRes);
    }
  }
  return best;
}

TEST(TerrainDescriptorsTest, NamesAreFixedUniqueAndInOrder) {
  const auto& names = descriptorNames();
  ASSERT_EQ(names.size(), kDescriptorCount);
  EXPECT_EQ(names[0], "k1_3x3");
  EXPECT_EQ(names[static_cast<std::size_t>(D::kK2Mean9x9)], "k2_9x9");
  EXPECT_EQ(names[static_cast<std::size_t>(D::kDropFoot)], "drop_foot");
  EXPECT_EQ(names[static_cast<std::size_t>(D::kRise30mm)], "rise_r30mm");
  EXPECT_EQ(names[static_cast<std::size_t>(D::kSlope)], "slope");
  EXPECT_EQ(names[static_cast<std::size_t>(D::kEdgeDistance)], "edge_distance");
  EXPECT_EQ(names[kDescriptorCount - 1], "certainty");
  EXPECT_EQ(static_cast<std::size_t>(D::kCertainty) + 1, kDescriptorCount);
  EXPECT_EQ(std::set<std::string_view>(names.begin(), names.end()).size(), kDescriptorCount);
}

TEST(TerrainDescriptorsTest, PlanesOfSeveralSlopes) {
  // Gradients (a, b) = dz/dx, dz/dy; all below the edge threshold over 4 cm.
  const std::vector<std::pair<double, double>> gradients = {
      {0.0, 0.0}, {0.1, 0.0}, {0.0, -0.2}, {0.15, 0.1}, {-0.05, 0.3}};
  for (const auto& [a, b] : gradients) {
    const HeightGrid map =
        makeMap(31, 31, [a, b](double x, double y) { return a * x + b * y + 0.02; });
    const DescriptorVector v = computeDescriptors(map, nullptr, {15, 15});
    SCOPED_TRACE(::testing::Message() << "gradient " << a << ", " << b);
    EXPECT_NEAR(get(v, D::kK1Mean3x3), 0.0, kTol);
    EXPECT_NEAR(get(v, D::kK1Mean5x5), 0.0, kTol);
    EXPECT_NEAR(get(v, D::kK1Mean9x9), 0.0, kTol);
    EXPECT_NEAR(get(v, D::kK2Mean3x3), planeK2(a, b, 1), kTol);
    EXPECT_NEAR(get(v, D::kK2Mean5x5), planeK2(a, b, 2), kTol);
    EXPECT_NEAR(get(v, D::kK2Mean9x9), planeK2(a, b, 4), kTol);
    EXPECT_NEAR(get(v, D::kSlope), std::atan(std::hypot(a, b)), kTol);
    EXPECT_NEAR(get(v, D::kPlaneRms), 0.0, kRmsTol);
    // On a plane the drop is the rise (the disc is symmetric).
    EXPECT_NEAR(get(v, D::kDropFoot), planeMaxOverDisc(a, b, 0.008), kTol);
    EXPECT_NEAR(get(v, D::kRiseFoot), planeMaxOverDisc(a, b, 0.008), kTol);
    EXPECT_NEAR(get(v, D::kDrop15mm), planeMaxOverDisc(a, b, 0.015), kTol);
    EXPECT_NEAR(get(v, D::kRise30mm), planeMaxOverDisc(a, b, 0.03), kTol);
    EXPECT_EQ(get(v, D::kEdgeDistance), 0.04);
    EXPECT_EQ(get(v, D::kCertainty), 0.0);
  }
}

TEST(TerrainDescriptorsTest, PlaneAlongXHasTheCellCountClosedForms) {
  const double a = 0.2;
  const HeightGrid map = makeMap(31, 31, [a](double x, double) { return a * x; });
  const DescriptorVector v = computeDescriptors(map, nullptr, {15, 15});
  // Mean |dj| over the other cells: 6/8, 30/24, 180/80.
  EXPECT_NEAR(get(v, D::kK2Mean3x3), 0.75 * a * kRes, kTol);
  EXPECT_NEAR(get(v, D::kK2Mean5x5), 1.25 * a * kRes, kTol);
  EXPECT_NEAR(get(v, D::kK2Mean9x9), 2.25 * a * kRes, kTol);
  // Discs reach 1, 3 and 6 cells along x.
  EXPECT_NEAR(get(v, D::kDropFoot), a * 1 * kRes, kTol);
  EXPECT_NEAR(get(v, D::kRise15mm), a * 3 * kRes, kTol);
  EXPECT_NEAR(get(v, D::kDrop30mm), a * 6 * kRes, kTol);
}

TEST(TerrainDescriptorsTest, SteepPlaneHasItsEdgeWhereTheDifferenceExceedsTheThreshold) {
  // 0.8 per metre: 4, 8, 12, 16 mm at 1..4 cells; only 4 cells along x exceed 1.5 cm.
  const HeightGrid map = makeMap(31, 31, [](double x, double) { return 0.8 * x; });
  const DescriptorVector v = computeDescriptors(map, nullptr, {15, 15});
  EXPECT_DOUBLE_EQ(get(v, D::kEdgeDistance), 4 * kRes);
  EXPECT_NEAR(get(v, D::kSlope), std::atan(0.8), kTol);
}

TEST(TerrainDescriptorsTest, StepOfKnownHeightAtKnownDistance) {
  const double h = 0.03;
  const int j0 = 20;  // first high column
  HeightGrid map = makeMap(41, 41, [](double, double) { return 0.0; });
  for (int i = 0; i < 41; ++i)
    for (int j = j0; j < 41; ++j)
      map(i, j) = h;

  for (int k = 1; k <= 10; ++k) {  // low cell k columns before the step
    const DescriptorVector v = computeDescriptors(map, nullptr, {20, j0 - k});
    SCOPED_TRACE(::testing::Message() << "low side, " << k << " cells from the step");
    EXPECT_EQ(get(v, D::kDropFoot), 0.0);
    EXPECT_EQ(get(v, D::kDrop30mm), 0.0);
    EXPECT_EQ(get(v, D::kRiseFoot), k <= 1 ? h : 0.0);
    EXPECT_EQ(get(v, D::kRise15mm), k <= 3 ? h : 0.0);
    EXPECT_EQ(get(v, D::kRise30mm), k <= 6 ? h : 0.0);
    EXPECT_DOUBLE_EQ(get(v, D::kEdgeDistance), std::min(k * kRes, 0.04));
  }
  for (int m = 0; m <= 10; ++m) {  // high cell m columns past the first high one
    const DescriptorVector v = computeDescriptors(map, nullptr, {20, j0 + m});
    SCOPED_TRACE(::testing::Message() << "high side, column " << m);
    EXPECT_EQ(get(v, D::kRiseFoot), 0.0);
    EXPECT_EQ(get(v, D::kDropFoot), m + 1 <= 1 ? h : 0.0);
    EXPECT_EQ(get(v, D::kDrop15mm), m + 1 <= 3 ? h : 0.0);
    EXPECT_EQ(get(v, D::kDrop30mm), m + 1 <= 6 ? h : 0.0);
    EXPECT_DOUBLE_EQ(get(v, D::kEdgeDistance), std::min((m + 1) * kRes, 0.04));
  }
  // Window sums: 3 of 8, 10 of 24, 36 of 80 cells lower at the top edge.
  const DescriptorVector top = computeDescriptors(map, nullptr, {20, j0});
  EXPECT_NEAR(get(top, D::kK1Mean3x3), 3 * h / 8, kTol);
  EXPECT_NEAR(get(top, D::kK2Mean3x3), 3 * h / 8, kTol);
  EXPECT_NEAR(get(top, D::kK1Mean5x5), 10 * h / 24, kTol);
  EXPECT_NEAR(get(top, D::kK1Mean9x9), 36 * h / 80, kTol);
  const DescriptorVector foot = computeDescriptors(map, nullptr, {20, j0 - 1});
  EXPECT_NEAR(get(foot, D::kK1Mean3x3), -3 * h / 8, kTol);
  EXPECT_NEAR(get(foot, D::kK2Mean5x5), 10 * h / 24, kTol);
  const DescriptorVector near_top = computeDescriptors(map, nullptr, {20, j0 + 1});
  EXPECT_NEAR(get(near_top, D::kK1Mean3x3), 0.0, kTol);
  EXPECT_NEAR(get(near_top, D::kK1Mean5x5), 5 * h / 24, kTol);
  // A step of exactly the threshold is no edge (the difference must exceed it).
  HeightGrid threshold_step = makeMap(41, 41, [](double, double) { return 0.0; });
  for (int i = 0; i < 41; ++i)
    for (int j = j0; j < 41; ++j)
      threshold_step(i, j) = 0.015;
  EXPECT_EQ(get(computeDescriptors(threshold_step, nullptr, {20, j0 - 1}), D::kEdgeDistance), 0.04);
  // A step below the threshold is no edge.
  HeightGrid low_step = map;
  for (double& z : low_step.values())
    z *= 0.4;  // 1.2 cm
  EXPECT_EQ(get(computeDescriptors(low_step, nullptr, {20, j0 - 1}), D::kEdgeDistance), 0.04);
}

// 0.009 / 0.003 rounds to 2.9999999999999996: the disc still includes the
// cells 3 cells away.
TEST(TerrainDescriptorsTest, RadiusOfAWholeNumberOfCellsIncludesThatDistance) {
  const double res = 0.003;
  HeightGrid map = makeMap(
      21, 21, [](double, double) { return 0.0; }, res);
  map(10, 13) = 0.01;
  TerrainDescriptorParams p;
  p.foot_radius = 0.009;
  EXPECT_EQ(get(computeDescriptors(map, nullptr, {10, 10}, p), D::kRiseFoot), 0.01);
  p.foot_radius = 0.0089;
  EXPECT_EQ(get(computeDescriptors(map, nullptr, {10, 10}, p), D::kRiseFoot), 0.0);
  DescriptorWorkspace ws;
  DescriptorBlock block;
  p.foot_radius = 0.009;
  computeDescriptorMap(map, nullptr, p, ws, block);
  EXPECT_EQ(block.at(D::kRiseFoot, 10, 10), 0.01);
}

TEST(TerrainDescriptorsTest, Bump) {
  const double h = 0.02;
  HeightGrid map = makeMap(31, 31, [](double, double) { return 0.01; });
  map(15, 15) += h;
  const DescriptorVector top = computeDescriptors(map, nullptr, {15, 15});
  for (D d : {D::kK1Mean3x3, D::kK2Mean3x3, D::kK1Mean5x5, D::kK2Mean5x5, D::kK1Mean9x9,
              D::kK2Mean9x9, D::kDropFoot, D::kDrop15mm, D::kDrop30mm}) {
    EXPECT_NEAR(get(top, d), h, kTol) << descriptorNames()[static_cast<std::size_t>(d)];
  }
  EXPECT_EQ(get(top, D::kRiseFoot), 0.0);
  EXPECT_EQ(get(top, D::kRise30mm), 0.0);
  EXPECT_NEAR(get(top, D::kSlope), 0.0, kTol);
  EXPECT_NEAR(get(top, D::kPlaneRms), h * std::sqrt(24.0) / 25.0, kTol);
  EXPECT_DOUBLE_EQ(get(top, D::kEdgeDistance), kRes);

  // A cell 2 cells east, 1 north (distance √5 cells ≈ 11.2 mm).
  const DescriptorVector side = computeDescriptors(map, nullptr, {14, 13});
  EXPECT_EQ(get(side, D::kRiseFoot), 0.0);
  EXPECT_NEAR(get(side, D::kRise15mm), h, kTol);
  EXPECT_NEAR(get(side, D::kK1Mean3x3), 0.0, kTol);
  EXPECT_NEAR(get(side, D::kK1Mean5x5), -h / 24, kTol);
  EXPECT_NEAR(get(side, D::kK2Mean9x9), h / 80, kTol);
  EXPECT_DOUBLE_EQ(get(side, D::kEdgeDistance), kRes * std::sqrt(5.0));
  // The bump lies off-centre in the 5 × 5 plane window: the plane tilts.
  EXPECT_GT(get(side, D::kSlope), 0.0);
}

TEST(TerrainDescriptorsTest, UnknownHeightsAndBorders) {
  HeightGrid map = makeMap(31, 31, [](double, double) { return 0.0; });
  map(10, 10) = kNaN;
  map(10, 20) = 0.05;  // a bump, next to an unknown cell
  map(10, 21) = kNaN;

  // Unknown centre: every descriptor but the certainty is NaN.
  const DescriptorVector centre = computeDescriptors(map, nullptr, {10, 10});
  for (std::size_t d = 0; d + 1 < kDescriptorCount; ++d)
    EXPECT_TRUE(std::isnan(centre[d])) << descriptorNames()[d];
  EXPECT_EQ(get(centre, D::kCertainty), 0.0);

  // Unknown neighbour: the means and the plane are over the known cells;
  // drop, rise and the edge search skip it.
  const DescriptorVector next = computeDescriptors(map, nullptr, {10, 11});
  EXPECT_EQ(get(next, D::kK1Mean3x3), 0.0);
  EXPECT_EQ(get(next, D::kK2Mean9x9), 0.0);
  EXPECT_EQ(get(next, D::kSlope), 0.0);
  EXPECT_EQ(get(next, D::kPlaneRms), 0.0);
  EXPECT_EQ(get(next, D::kDropFoot), 0.0);
  EXPECT_EQ(get(next, D::kRise30mm), 0.0);
  EXPECT_EQ(get(next, D::kEdgeDistance), 0.04);
  // Beside the bump: 7 known cells of the 3 × 3 block, one of them 5 cm up.
  const DescriptorVector beside = computeDescriptors(map, nullptr, {10, 19});
  EXPECT_NEAR(get(beside, D::kK1Mean3x3), -0.05 / 8.0, kTol);
  const DescriptorVector between = computeDescriptors(map, nullptr, {11, 21});
  EXPECT_NEAR(get(between, D::kK1Mean3x3), -0.05 / 7.0, kTol);
  EXPECT_NEAR(get(between, D::kK2Mean3x3), 0.05 / 7.0, kTol);
  EXPECT_NEAR(get(between, D::kK2Mean5x5), 0.05 / 23.0, kTol);
  // The bump's neighbourhood: the unknown cell is skipped, the bump is not.
  const DescriptorVector bump = computeDescriptors(map, nullptr, {10, 20});
  EXPECT_NEAR(get(bump, D::kDropFoot), 0.05, kTol);
  EXPECT_EQ(get(bump, D::kEdgeDistance), kRes);

  // Border and corner: cells outside the map are unknown. On a border row
  // more than half of every window is on the map; in a corner less.
  const DescriptorVector border = computeDescriptors(map, nullptr, {0, 5});
  EXPECT_EQ(get(border, D::kK1Mean3x3), 0.0);
  EXPECT_EQ(get(border, D::kK2Mean9x9), 0.0);
  EXPECT_EQ(get(border, D::kSlope), 0.0);
  const DescriptorVector corner = computeDescriptors(map, nullptr, {0, 0});
  EXPECT_TRUE(std::isnan(get(corner, D::kK1Mean3x3)));
  EXPECT_TRUE(std::isnan(get(corner, D::kK2Mean9x9)));
  EXPECT_TRUE(std::isnan(get(corner, D::kSlope)));
  EXPECT_TRUE(std::isnan(get(corner, D::kPlaneRms)));
  EXPECT_EQ(get(corner, D::kDrop30mm), 0.0);
  EXPECT_EQ(get(corner, D::kEdgeDistance), 0.04);
  // Off the map: all NaN, certainty included.
  for (CellIndex off : {CellIndex{-1, 5}, CellIndex{5, 31}, CellIndex{31, 31}}) {
    const DescriptorVector v = computeDescriptors(map, nullptr, off);
    for (double x : v)
      EXPECT_TRUE(std::isnan(x));
  }
}

// The plane through the known cells of a tilted plane with holes is that
// plane, for every cell whose window is at least half known.
TEST(TerrainDescriptorsTest, PlaneThroughTheKnownCellsOfAPlaneWithHolesIsThePlane) {
  std::mt19937 rng(kSeed + 7);
  std::uniform_real_distribution<double> gradient(-0.6, 0.6), unit(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const double a = gradient(rng), b = gradient(rng);
    HeightGrid map = makeMap(25, 25, [a, b](double x, double y) { return a * x + b * y + 0.01; });
    for (double& z : map.values()) {
      if (unit(rng) < 0.3) z = kNaN;
    }
    int checked = 0;
    for (int i = 2; i < 23; ++i) {
      for (int j = 2; j < 23; ++j) {
        if (std::isnan(map(i, j))) continue;
        int known = 0;
        for (int di = -2; di <= 2; ++di)
          for (int dj = -2; dj <= 2; ++dj)
            known += std::isnan(map(i + di, j + dj)) ? 0 : 1;
        const DescriptorVector v = computeDescriptors(map, nullptr, {i, j});
        if (2 * known < 25) {
          EXPECT_TRUE(std::isnan(get(v, D::kSlope))) << i << "," << j;
          continue;
        }
        EXPECT_NEAR(get(v, D::kSlope), std::atan(std::hypot(a, b)), 1e-9) << i << "," << j;
        EXPECT_NEAR(get(v, D::kPlaneRms), 0.0, 1e-7) << i << "," << j;
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
  }
}

// A window mean needs at least half of its other cells known: 4 of the 3 × 3
// block's 8, 12 of 24, 40 of 80.
TEST(TerrainDescriptorsTest, WindowMeansNeedHalfOfTheirCellsKnown) {
  HeightGrid map = makeMap(15, 15, [](double, double) { return 0.0; });
  const auto hide = [&map](std::initializer_list<std::pair<int, int>> cells) {
    for (auto [i, j] : cells)
      map(7 + i, 7 + j) = kNaN;
  };
  hide({{-1, -1}, {-1, 0}, {-1, 1}, {0, -1}});  // 4 of 8 left
  map(8, 8) = 0.02;
  const DescriptorVector four = computeDescriptors(map, nullptr, {7, 7});
  EXPECT_NEAR(get(four, D::kK1Mean3x3), -0.02 / 4.0, kTol);
  EXPECT_NEAR(get(four, D::kK2Mean3x3), 0.02 / 4.0, kTol);
  hide({{0, 1}});  // 3 of 8
  EXPECT_TRUE(std::isnan(get(computeDescriptors(map, nullptr, {7, 7}), D::kK1Mean3x3)));
  EXPECT_TRUE(std::isnan(get(computeDescriptors(map, nullptr, {7, 7}), D::kK2Mean3x3)));
  // The 5 × 5 block still has 19 of its 24.
  EXPECT_NEAR(get(computeDescriptors(map, nullptr, {7, 7}), D::kK2Mean5x5), 0.02 / 19.0, kTol);
}

TEST(TerrainDescriptorsTest, CertaintyComesFromTheGridAndIsZeroWhenUnknown) {
  const HeightGrid map = makeMap(9, 9, [](double, double) { return 0.0; });
  CertaintyGrid certainty(map.geometry(), 3);
  certainty(4, 5) = 0;
  EXPECT_EQ(get(computeDescriptors(map, &certainty, {4, 4}), D::kCertainty), 3.0);
  EXPECT_EQ(get(computeDescriptors(map, &certainty, {4, 5}), D::kCertainty), 0.0);
  EXPECT_EQ(get(computeDescriptors(map, nullptr, {4, 4}), D::kCertainty), 0.0);
  GridGeometry other = map.geometry();
  other.cols = 10;
  const CertaintyGrid wrong(other, 1);
  EXPECT_THROW((void)computeDescriptors(map, &wrong, {4, 4}), InputError);
  DescriptorWorkspace ws;
  DescriptorBlock block;
  EXPECT_THROW(computeDescriptorMap(map, &wrong, {}, ws, block), InputError);
}

bool sameValue(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

HeightGrid randomMap(int rows, int cols, std::mt19937& rng, double nan_fraction) {
  std::uniform_real_distribution<double> noise(-0.012, 0.012);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> gradient(-0.5, 0.5);
  const double a = gradient(rng), b = gradient(rng);
  HeightGrid map = makeMap(rows, cols, [a, b](double x, double y) {
    return a * x + b * y + 0.02 * std::sin(40.0 * x) * std::cos(31.0 * y);
  });
  for (double& z : map.values()) {
    z += noise(rng);
    if (unit(rng) < nan_fraction) z = kNaN;
  }
  // A few steps, so that edges are found at every distance.
  for (int s = 0; s < 3; ++s) {
    const int j0 = std::uniform_int_distribution<int>(0, cols - 1)(rng);
    for (int i = 0; i < rows; ++i)
      for (int j = j0; j < cols; ++j)
        map(i, j) += 0.03;
  }
  return map;
}

// The block and map functions give bit-identical results to the per-cell
// function (same operations per cell in the same order).
TEST(TerrainDescriptorsTest, BlockAndMapEqualThePerCellFunctionBitForBit) {
  std::mt19937 rng(kSeed);
  DescriptorWorkspace ws;
  DescriptorBlock block;
  for (int trial = 0; trial < 12; ++trial) {
    const int rows = std::uniform_int_distribution<int>(1, 50)(rng);
    const int cols = std::uniform_int_distribution<int>(1, 70)(rng);
    const HeightGrid map = randomMap(rows, cols, rng, trial % 3 == 0 ? 0.0 : 0.05);
    CertaintyGrid certainty(map.geometry());
    for (std::uint8_t& c : certainty.values())
      c = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 5)(rng));
    TerrainDescriptorParams p;
    if (trial % 2 == 1) {
      p.foot_radius = 0.011;
      p.plane_half_width = 1 + trial % 4;
      p.edge_threshold = 0.01;
      p.edge_max_distance = 0.025;
    }
    const CertaintyGrid* cert = trial % 4 == 0 ? nullptr : &certainty;

    computeDescriptorMap(map, cert, p, ws, block);
    ASSERT_EQ(block.rows, rows);
    ASSERT_EQ(block.cols, cols);
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        const DescriptorVector v = computeDescriptors(map, cert, {i, j}, p);
        for (std::size_t d = 0; d < kDescriptorCount; ++d) {
          ASSERT_TRUE(sameValue(block.at(static_cast<D>(d), i, j), v[d]))
              << "trial " << trial << " cell " << i << "," << j << " " << descriptorNames()[d]
              << ": map " << block.at(static_cast<D>(d), i, j) << " cell " << v[d];
        }
      }
    }
    // A 15 × 15 block partly off the map.
    const CellIndex first{std::uniform_int_distribution<int>(-10, rows)(rng),
                          std::uniform_int_distribution<int>(-10, cols)(rng)};
    computeDescriptorBlock(map, cert, first, 15, 15, p, ws, block);
    for (int r = 0; r < 15; ++r) {
      for (int c = 0; c < 15; ++c) {
        const DescriptorVector v = computeDescriptors(map, cert, {first.row + r, first.col + c}, p);
        for (std::size_t d = 0; d < kDescriptorCount; ++d) {
          ASSERT_TRUE(sameValue(block.at(static_cast<D>(d), r, c), v[d]))
              << "trial " << trial << " block entry " << r << "," << c << " "
              << descriptorNames()[d];
        }
      }
    }
  }
}

// Heights that make ties and signed zeros likely: whole millimetres, zeros of
// both signs, plateaus and holes. Max/min searches that visit the cells in
// another order must still return the per-cell function's bits.
HeightGrid tieMap(int rows, int cols, double resolution, std::mt19937& rng, double nan_fraction) {
  HeightGrid map = makeMap(
      rows, cols, [](double, double) { return 0.0; }, resolution);
  std::uniform_int_distribution<int> level(-3, 3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double& z : map.values()) {
    // Mostly zeros, so that whole discs hold nothing but zeros of both signs.
    const int l = unit(rng) < 0.75 ? 0 : level(rng);
    z = l == 0 ? (unit(rng) < 0.5 ? -0.0 : 0.0) : 0.01 * l;
    if (unit(rng) < nan_fraction) z = kNaN;
  }
  // A hole of unknown heights.
  const int i0 = std::uniform_int_distribution<int>(0, rows - 1)(rng);
  const int j0 = std::uniform_int_distribution<int>(0, cols - 1)(rng);
  for (int i = i0; i < std::min(rows, i0 + 5); ++i)
    for (int j = j0; j < std::min(cols, j0 + 7); ++j)
      map(i, j) = kNaN;
  return map;
}

void expectBlockEqualsCells(const HeightGrid& map, const CertaintyGrid* cert, CellIndex first,
                            int rows, int cols, const TerrainDescriptorParams& p,
                            DescriptorWorkspace& ws, const std::string& what) {
  DescriptorBlock block;
  computeDescriptorBlock(map, cert, first, rows, cols, p, ws, block);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const DescriptorVector v = computeDescriptors(map, cert, {first.row + r, first.col + c}, p);
      for (std::size_t d = 0; d < kDescriptorCount; ++d) {
        ASSERT_TRUE(sameValue(block.at(static_cast<D>(d), r, c), v[d]))
            << what << " entry " << r << "," << c << " " << descriptorNames()[d] << ": block "
            << block.at(static_cast<D>(d), r, c) << " cell " << v[d];
      }
    }
  }
}

// As above over a wider range of parameters, resolutions and block shapes
// (every width modulo the kernels' chunk), on maps of ties and signed zeros.
TEST(TerrainDescriptorsTest, BlocksEqualThePerCellFunctionOverManyParameters) {
  std::mt19937 rng(kSeed + 1);
  DescriptorWorkspace ws;
  const std::array<double, 4> resolutions = {0.005, 0.004, 0.0025, 0.01};
  for (int trial = 0; trial < 24; ++trial) {
    const double res = resolutions[static_cast<std::size_t>(trial) % resolutions.size()];
    TerrainDescriptorParams p;
    p.foot_radius = std::uniform_real_distribution<double>(0.002, 0.015)(rng);
    if (trial % 3 == 0) p.foot_radius = res * (res < 0.0075 ? 2 : 1);  // a whole number of cells
    p.plane_half_width = 1 + trial % 10;
    p.edge_threshold =
        trial % 4 == 0 ? 0.005 : std::uniform_real_distribution<double>(0.002, 0.05)(rng);
    p.edge_max_distance = std::uniform_real_distribution<double>(0.004, 0.06)(rng);
    if (trial % 5 == 0) p.edge_max_distance = std::min(0.2, 60 * res);  // the widest margin
    const int rows = std::uniform_int_distribution<int>(1, 40)(rng);
    const int cols = std::uniform_int_distribution<int>(1, 40)(rng);
    HeightGrid map = tieMap(rows, cols, res, rng, 0.1);
    if (trial % 2 == 1) {
      const HeightGrid rough = randomMap(rows, cols, rng, 0.2);
      std::copy(rough.values().begin(), rough.values().end(), map.values().begin());
    }
    CertaintyGrid certainty(map.geometry());
    for (std::uint8_t& c : certainty.values())
      c = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 5)(rng));
    const CertaintyGrid* cert = trial % 3 == 1 ? nullptr : &certainty;
    const std::string what = "trial " + std::to_string(trial);
    expectBlockEqualsCells(map, cert, {0, 0}, rows, cols, p, ws, what + " map");
    for (int b = 0; b < 3; ++b) {
      const int block_rows = std::uniform_int_distribution<int>(1, 20)(rng);
      const int block_cols = std::uniform_int_distribution<int>(1, 37)(rng);
      const CellIndex first{std::uniform_int_distribution<int>(-block_rows - 2, rows + 2)(rng),
                            std::uniform_int_distribution<int>(-block_cols - 2, cols + 2)(rng)};
      expectBlockEqualsCells(map, cert, first, block_rows, block_cols, p, ws,
                             what + " block " + std::to_string(b));
    }
  }
}

// The edge search stops early per group of columns; on a map with edges at
// every distance the result must still be the nearest one. Checked against
// a brute-force search written here.
TEST(TerrainDescriptorsTest, EdgeDistanceMatchesABruteForceSearch) {
  std::mt19937 rng(kSeed + 1);
  const HeightGrid map = randomMap(60, 90, rng, 0.02);
  DescriptorWorkspace ws;
  DescriptorBlock block;
  computeDescriptorMap(map, nullptr, {}, ws, block);
  int found = 0;
  for (int i = 0; i < map.rows(); ++i) {
    for (int j = 0; j < map.cols(); ++j) {
      const double zc = map(i, j);
      double best = 0.04;
      for (int di = -8; di <= 8; ++di) {
        for (int dj = -8; dj <= 8; ++dj) {
          const CellIndex n{i + di, j + dj};
          if (!map.geometry().contains(n) || std::isnan(map(n))) continue;
          const double dist = kRes * std::sqrt(double(di * di + dj * dj));
          if (dist <= 0.04 + 1e-12 && std::fabs(map(n) - zc) > 0.015) best = std::min(best, dist);
        }
      }
      const double got = block.at(D::kEdgeDistance, i, j);
      if (std::isnan(zc)) {
        EXPECT_TRUE(std::isnan(got));
        continue;
      }
      EXPECT_NEAR(got, best, 1e-15) << i << "," << j;
      if (best < 0.04) ++found;
    }
  }
  EXPECT_GT(found, 1000);  // the map has edges
}

// The 3 × 3 means are K1/8 and K2/8, up to the rounding of another summation order.
TEST(TerrainDescriptorsTest, ThreeByThreeMeansAreAnEighthOfK1AndK2) {
  std::mt19937 rng(kSeed + 3);
  const HeightGrid map = randomMap(30, 30, rng, 0.03);
  int compared = 0;
  for (int i = 0; i < map.rows(); ++i) {
    for (int j = 0; j < map.cols(); ++j) {
      const DescriptorVector v = computeDescriptors(map, nullptr, {i, j});
      const double k1 = coefficientK1(map, {i, j}), k2 = coefficientK2(map, {i, j});
      // K1 needs all eight neighbours; the mean only half of them.
      if (std::isnan(k1)) continue;
      ASSERT_FALSE(std::isnan(get(v, D::kK1Mean3x3))) << i << "," << j;
      ASSERT_FALSE(std::isnan(k2)) << i << "," << j;
      EXPECT_NEAR(8.0 * get(v, D::kK1Mean3x3), k1, 1e-15) << i << "," << j;
      EXPECT_NEAR(8.0 * get(v, D::kK2Mean3x3), k2, 1e-15) << i << "," << j;
      ++compared;
    }
  }
  EXPECT_GT(compared, 400);
}

TEST(TerrainDescriptorsTest, ParamsValidation) {
  EXPECT_NO_THROW(TerrainDescriptorParams{}.validate());
  const auto bad = [](auto mutate) {
    TerrainDescriptorParams p;
    mutate(p);
    return p;
  };
  const std::vector<TerrainDescriptorParams> invalid = {
      bad([](auto& p) { p.foot_radius = 0.0; }),
      bad([](auto& p) { p.foot_radius = -0.001; }),
      bad([](auto& p) { p.foot_radius = 0.016; }),
      bad([](auto& p) { p.foot_radius = kNaN; }),
      bad([](auto& p) { p.plane_half_width = 0; }),
      bad([](auto& p) { p.plane_half_width = 11; }),
      bad([](auto& p) { p.edge_threshold = 0.0; }),
      bad([](auto& p) { p.edge_threshold = std::numeric_limits<double>::infinity(); }),
      bad([](auto& p) { p.edge_max_distance = 0.0; }),
      bad([](auto& p) { p.edge_max_distance = 0.5; }),
      bad([](auto& p) { p.edge_max_distance = kNaN; }),
  };
  const HeightGrid map = makeMap(5, 5, [](double, double) { return 0.0; });
  DescriptorWorkspace ws;
  DescriptorBlock block;
  for (const auto& p : invalid) {
    EXPECT_THROW(p.validate(), InputError);
    EXPECT_THROW((void)computeDescriptors(map, nullptr, {2, 2}, p), InputError);
    EXPECT_THROW(computeDescriptorMap(map, nullptr, p, ws, block), InputError);
  }
  // Cells so fine that the radii span more than 64 cells.
  const HeightGrid fine = makeMap(
      5, 5, [](double, double) { return 0.0; }, 0.0001);
  EXPECT_THROW((void)computeDescriptors(fine, nullptr, {2, 2}), InputError);
  EXPECT_THROW(computeDescriptorMap(fine, nullptr, {}, ws, block), InputError);
  EXPECT_THROW(computeDescriptorBlock(map, nullptr, {0, 0}, 0, 3, {}, ws, block), InputError);
  EXPECT_THROW(computeDescriptorMap(HeightGrid{}, nullptr, {}, ws, block), InputError);
}

TEST(TerrainDescriptorsTest, RepeatedCallsReuseTheBuffers) {
  std::mt19937 rng(kSeed + 2);
  const HeightGrid map = randomMap(40, 40, rng, 0.0);
  DescriptorWorkspace ws;
  DescriptorBlock block;
  computeDescriptorMap(map, nullptr, {}, ws, block);
  const double* padded = ws.padded_.data();
  computeDescriptorMap(map, nullptr, {}, ws, block);
  computeDescriptorBlock(map, nullptr, {3, 3}, 15, 15, {}, ws, block);
  computeDescriptorMap(map, nullptr, {}, ws, block);
  EXPECT_EQ(ws.padded_.data(), padded);
  const double* again = block.values.data();
  computeDescriptorMap(map, nullptr, {}, ws, block);
  EXPECT_EQ(block.values.data(), again);
}

}  // namespace
}  // namespace foothold
