#include "foothold/features/terrain_coefficients.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "foothold/core/error.hpp"
#include "support/analytic_map.hpp"

namespace foothold {
namespace {

constexpr unsigned kSeed = 20100503;        // one seed for every random test
constexpr double kHeightTolerance = 1e-12;  // K1, K2, K4 [m]
// K3 is an arccos: a cosine rounded to 1 ulp moves the angle by up to
// ~1e-16 / sin(K3), so compare angles only away from 0 and π at this level.
constexpr double kAngleTolerance = 1e-9;  // [rad]
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

HeightGrid makeMap(int rows, int cols, double resolution, Eigen::Vector2d origin,
                   const std::function<double(double, double)>& height) {
  return test_support::analyticMap(rows, cols, resolution, origin, height);
}

HeightGrid flatMap(int rows, int cols, double z = 0.0) {
  return makeMap(rows, cols, 0.005, {0.0, 0.0}, [z](double, double) { return z; });
}

HeightGrid roughMap(int rows, int cols, std::mt19937& rng) {
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  HeightGrid map = makeMap(rows, cols, 0.005, {-0.1, 0.2}, [](double x, double y) {
    return 0.02 * std::sin(25.0 * x) * std::cos(17.0 * y);
  });
  for (double& z : map.values())
    z += noise(rng);
  return map;
}

Eigen::Vector3d randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector3d f;
  do {
    f = {normal(rng), normal(rng), normal(rng)};
  } while (f.norm() < 1e-3);
  return f * std::uniform_real_distribution<double>(0.01, 10.0)(rng);  // any length
}

// Angle between two vectors, robust near 0 and π (the closed form K3 is
// compared against).
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// ---------------------------------------------------------------------------
// An independent implementation straight from the definitions of
// docs/features.md, as the oracle for the optimised paths: explicit neighbour
// vectors and Eigen cross products.

// Ring of 8 neighbours counter-clockwise seen from above, from +x; as (dx, dy)
// in cells. Rows run along +y (cell (i, j) centre y = origin_y + i·res).
constexpr std::array<std::array<int, 2>, 8> kRingXY = {
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

double oracleHeight(const HeightGrid& map, int row, int col) {
  return map.geometry().contains({row, col}) ? map(row, col) : kNaN;
}

TerrainCoefficients oracle(const HeightGrid& map, CellIndex cell, const Eigen::Vector3d& f,
                           const Eigen::Vector2d& nominal) {
  TerrainCoefficients k;
  const double zc = oracleHeight(map, cell.row, cell.col);
  k.k1 = 0.0;
  k.k2 = 0.0;
  for (int di = -1; di <= 1; ++di) {
    for (int dj = -1; dj <= 1; ++dj) {
      const double diff = zc - oracleHeight(map, cell.row + di, cell.col + dj);
      k.k1 += diff;
      k.k2 += std::abs(diff);
    }
  }
  // Ring neighbours used: all 8 closing the ring when f is vertical, else the
  // 5 centred on the neighbour whose direction has the largest cosine with f_xy.
  std::vector<int> used;
  const Eigen::Vector2d fh(f.x(), f.y());
  if (fh.norm() <= 1e-9 * f.norm()) {
    for (int k8 = 0; k8 <= 8; ++k8)
      used.push_back(k8 % 8);
  } else {
    int best = 0;
    double best_cos = -2.0;
    for (int r = 0; r < 8; ++r) {
      const Eigen::Vector2d u(kRingXY[r][0], kRingXY[r][1]);
      const double c = u.normalized().dot(fh.normalized());
      if (c > best_cos) {
        best_cos = c;
        best = r;
      }
    }
    for (int offset = -2; offset <= 2; ++offset)
      used.push_back((best + offset + 8) % 8);
  }
  const double res = map.resolution();
  std::vector<Eigen::Vector3d> s;
  for (int r : used) {
    const int dx = kRingXY[r][0], dy = kRingXY[r][1];
    s.emplace_back(dx * res, dy * res, oracleHeight(map, cell.row + dy, cell.col + dx) - zc);
  }
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    n += s[i].cross(s[i + 1]);
  const double cosine = n.dot(f) / (n.norm() * f.norm());
  k.k3 = std::acos(std::clamp(cosine, -1.0, 1.0));
  if (std::isnan(cosine)) k.k3 = kNaN;
  const Eigen::Vector2d centre = cellCentre(map.geometry(), cell);
  k.k4 = map.geometry().contains(cell) ? (centre - nominal).norm() : kNaN;
  return k;
}

// Both NaN, or both numbers within `tolerance`.
void expectSame(double expected, double actual, double tolerance, const char* what) {
  if (std::isnan(expected)) {
    EXPECT_TRUE(std::isnan(actual)) << what << ": expected NaN, got " << actual;
  } else {
    EXPECT_NEAR(expected, actual, tolerance) << what;
  }
}

void expectSame(const TerrainCoefficients& expected, const TerrainCoefficients& actual,
                double angle_tolerance = kAngleTolerance) {
  expectSame(expected.k1, actual.k1, kHeightTolerance, "K1");
  expectSame(expected.k2, actual.k2, kHeightTolerance, "K2");
  expectSame(expected.k3, actual.k3, angle_tolerance, "K3");
  expectSame(expected.k4, actual.k4, kHeightTolerance, "K4");
}

// The window, map and single-cell paths share their arithmetic: bit for bit.
void expectIdentical(const TerrainCoefficients& expected, const TerrainCoefficients& actual) {
  expectSame(expected.k1, actual.k1, 0.0, "K1");
  expectSame(expected.k2, actual.k2, 0.0, "K2");
  expectSame(expected.k3, actual.k3, 0.0, "K3");
  expectSame(expected.k4, actual.k4, 0.0, "K4");
}

// ---------------------------------------------------------------------------
// Closed forms.

TEST(TerrainCoefficients, FlatGroundFootStraightDownGivesPi) {
  const HeightGrid map = flatMap(5, 5, 0.37);
  const TerrainCoefficients k = computeCoefficients(map, {2, 2}, {0, 0, -1}, {0.0, 0.0});
  EXPECT_EQ(k.k1, 0.0);
  EXPECT_EQ(k.k2, 0.0);
  EXPECT_NEAR(k.k3, kPi, 1e-15);
  // n points up: a foot moving up is parallel to it, a horizontal one is at 90°.
  EXPECT_NEAR(coefficientK3(map, {2, 2}, {0, 0, 2}), 0.0, 1e-15);
  EXPECT_NEAR(coefficientK3(map, {2, 2}, {1, 0, 0}), kPi / 2, 1e-15);
  EXPECT_NEAR(coefficientK3(map, {2, 2}, {-1, -1, 0}), kPi / 2, 1e-15);
}

TEST(TerrainCoefficients, PlanesHaveZeroK1SlopeK2AndNormalAngleK3) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> slope(-1.5, 1.5);
  std::uniform_real_distribution<double> offset(-1.0, 1.0);
  const std::array<double, 3> resolutions = {0.005, 0.01, 0.0213};
  for (int trial = 0; trial < 300; ++trial) {
    const double a = slope(rng), b = slope(rng), c = offset(rng);
    const double res = resolutions[trial % resolutions.size()];
    const HeightGrid map = makeMap(6, 7, res, {offset(rng), offset(rng)},
                                   [&](double x, double y) { return a * x + b * y + c; });
    const Eigen::Vector3d f = trial % 10 == 0 ? Eigen::Vector3d(0, 0, -0.5) : randomDirection(rng);
    const Eigen::Vector3d plane_normal(-a, -b, 1.0);
    double expected_k2 = 0.0;
    for (const auto& d : kRingXY)
      expected_k2 += std::abs(a * d[0] * res + b * d[1] * res);
    const Eigen::Vector2d nominal(offset(rng), offset(rng));
    for (CellIndex cell : {CellIndex{1, 1}, CellIndex{3, 4}, CellIndex{4, 5}}) {
      SCOPED_TRACE(::testing::Message() << "trial " << trial << " cell " << cell.row << ","
                                        << cell.col << " a=" << a << " b=" << b);
      const TerrainCoefficients k = computeCoefficients(map, cell, f, nominal);
      EXPECT_NEAR(k.k1, 0.0, kHeightTolerance);
      EXPECT_NEAR(k.k2, expected_k2, kHeightTolerance);
      EXPECT_NEAR(k.k3, angleBetween(f, plane_normal), kAngleTolerance);
      EXPECT_NEAR(k.k4, (cellCentre(map.geometry(), cell) - nominal).norm(), kHeightTolerance);
    }
  }
}

TEST(TerrainCoefficients, StepEdgeIsPositiveOnTopAndNegativeAtTheBase) {
  constexpr double h = 0.03;
  // High for columns ≥ 4 (x ≥ 0.02 m): column 4 is the top edge, column 3 the base.
  const HeightGrid map =
      makeMap(7, 8, 0.005, {0.0, 0.0}, [](double x, double) { return x > 0.0175 ? h : 0.0; });
  EXPECT_NEAR(coefficientK1(map, {3, 4}), 3 * h, kHeightTolerance);
  EXPECT_NEAR(coefficientK1(map, {3, 3}), -3 * h, kHeightTolerance);
  EXPECT_NEAR(coefficientK2(map, {3, 4}), 3 * h, kHeightTolerance);
  EXPECT_NEAR(coefficientK2(map, {3, 3}), 3 * h, kHeightTolerance);
  // Away from the edge the ground is flat on both levels.
  EXPECT_NEAR(coefficientK1(map, {3, 6}), 0.0, kHeightTolerance);
  EXPECT_NEAR(coefficientK2(map, {3, 1}), 0.0, kHeightTolerance);
}

TEST(TerrainCoefficients, PitIsNegativeAndBumpPositive) {
  constexpr double h = 0.02;
  HeightGrid pit = flatMap(5, 5, 0.1);
  pit(2, 2) -= h;
  EXPECT_NEAR(coefficientK1(pit, {2, 2}), -8 * h, kHeightTolerance);
  EXPECT_NEAR(coefficientK2(pit, {2, 2}), 8 * h, kHeightTolerance);
  EXPECT_NEAR(coefficientK1(pit, {2, 1}), h, kHeightTolerance);  // the rim sees one low cell

  HeightGrid bump = flatMap(5, 5, 0.1);
  bump(2, 2) += h;
  EXPECT_NEAR(coefficientK1(bump, {2, 2}), 8 * h, kHeightTolerance);
  EXPECT_NEAR(coefficientK2(bump, {2, 2}), 8 * h, kHeightTolerance);
}

TEST(TerrainCoefficients, K4IsTheHorizontalDistanceToTheNominalFoothold) {
  const HeightGrid map = makeMap(4, 6, 0.01, {0.5, -0.2}, [](double, double) { return 0.0; });
  // Cell (2, 3) is centred at (0.53, -0.18).
  EXPECT_NEAR(coefficientK4(map.geometry(), {2, 3}, {0.5, -0.22}), std::hypot(0.03, 0.04),
              kHeightTolerance);
  EXPECT_NEAR(coefficientK4(map.geometry(), {0, 0}, {0.5, -0.2}), 0.0, kHeightTolerance);
  EXPECT_TRUE(std::isnan(coefficientK4(map.geometry(), {4, 0}, {0.5, -0.2})));
}

// ---------------------------------------------------------------------------
// The K3 neighbour choice.

TEST(TerrainCoefficients, K3UsesTheFiveNeighboursFacingTheFoot) {
  // Raise only the west neighbour. A foot moving east (down) uses S, SE, E,
  // NE, N, so it sees flat ground; moving west it sees the raised cell.
  HeightGrid map = flatMap(5, 5);
  map(2, 1) = 0.01;
  const Eigen::Vector3d east(1.0, 0.0, -1.0), west(-1.0, 0.0, -1.0);
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  EXPECT_NEAR(coefficientK3(map, {2, 2}, east), angleBetween(east, up), kAngleTolerance);
  EXPECT_GT(std::abs(coefficientK3(map, {2, 2}, west) - angleBetween(west, up)), 1e-3);
  // A vertical foot uses all eight, the raised one included.
  EXPECT_GT(std::abs(coefficientK3(map, {2, 2}, {0, 0, -1}) - kPi), 1e-3);
}

TEST(TerrainCoefficients, K3MatchesTheOracleForEveryDirectionAroundTheRing) {
  std::mt19937 rng(kSeed + 1);
  const HeightGrid map = roughMap(9, 9, rng);
  // Directions on both sides of each halfway line (22.5° + k·45°) and on each
  // neighbour's own direction, tilted down.
  for (int k = 0; k < 8; ++k) {
    for (double delta_deg : {-1e-6, 1e-6, 22.5, 10.0, -10.0}) {
      const double angle = (22.5 + 45.0 * k + delta_deg) * kPi / 180.0;
      const Eigen::Vector3d f(std::cos(angle), std::sin(angle), -0.7);
      SCOPED_TRACE(::testing::Message() << "direction " << angle * 180.0 / kPi << " deg");
      for (CellIndex cell : {CellIndex{4, 4}, CellIndex{2, 6}, CellIndex{7, 1}}) {
        expectSame(oracle(map, cell, f, {0, 0}).k3, coefficientK3(map, cell, f), kAngleTolerance,
                   "K3");
      }
    }
  }
}

TEST(TerrainCoefficients, NearlyVerticalFootCountsAsVertical) {
  std::mt19937 rng(kSeed + 2);
  const HeightGrid map = roughMap(5, 5, rng);
  const double vertical = coefficientK3(map, {2, 2}, {0, 0, -1});
  // A horizontal part of rounding size (|f_xy| ≤ 1e-9 |f|) does not pick a
  // quadrant; a real one does.
  EXPECT_NEAR(coefficientK3(map, {2, 2}, {1e-12, -1e-12, -1}), vertical, kAngleTolerance);
  EXPECT_GT(std::abs(coefficientK3(map, {2, 2}, {1e-3, 0, -1}) - vertical), 1e-4);
}

TEST(TerrainCoefficients, FootDirectionLengthDoesNotMatterAndZeroIsUndefined) {
  std::mt19937 rng(kSeed + 3);
  const HeightGrid map = roughMap(5, 5, rng);
  const Eigen::Vector3d f(0.3, -0.2, -1.0);
  const double k3 = coefficientK3(map, {2, 2}, f);
  EXPECT_NEAR(coefficientK3(map, {2, 2}, f * 1e-300), k3, kAngleTolerance);
  EXPECT_NEAR(coefficientK3(map, {2, 2}, f * 1e300), k3, kAngleTolerance);
  EXPECT_TRUE(std::isnan(coefficientK3(map, {2, 2}, Eigen::Vector3d::Zero())));
  EXPECT_TRUE(std::isnan(coefficientK3(map, {2, 2}, {kNaN, 0, -1})));
  EXPECT_TRUE(
      std::isnan(coefficientK3(map, {2, 2}, {0, 0, -std::numeric_limits<double>::infinity()})));
  // K1, K2, K4 do not depend on f.
  const TerrainCoefficients k = computeCoefficients(map, {2, 2}, Eigen::Vector3d::Zero(), {0, 0});
  EXPECT_TRUE(std::isnan(k.k3));
  EXPECT_EQ(k.k1, coefficientK1(map, {2, 2}));
  EXPECT_FALSE(std::isnan(k.k4));
}

// ---------------------------------------------------------------------------
// Unknown heights and borders.

TEST(TerrainCoefficients, UnknownNeighbourMakesK1K2K3NaNButNotK4) {
  HeightGrid map = flatMap(5, 5);
  map(3, 3) = kNaN;  // north-east of (2, 2)
  const Eigen::Vector3d north_east(1.0, 1.0, -1.0);
  const TerrainCoefficients k = computeCoefficients(map, {2, 2}, north_east, {0.0, 0.0});
  EXPECT_TRUE(std::isnan(k.k1));
  EXPECT_TRUE(std::isnan(k.k2));
  EXPECT_TRUE(std::isnan(k.k3));
  EXPECT_NEAR(k.k4, std::hypot(0.01, 0.01), kHeightTolerance);
  EXPECT_TRUE(std::isnan(coefficientK3(map, {2, 2}, {0, 0, -1})));  // all 8 used

  // Unknown centre: nothing but K4.
  HeightGrid hole = flatMap(5, 5);
  hole(2, 2) = kNaN;
  const TerrainCoefficients h = computeCoefficients(hole, {2, 2}, north_east, {0.0, 0.0});
  EXPECT_TRUE(std::isnan(h.k1) && std::isnan(h.k2) && std::isnan(h.k3));
  EXPECT_FALSE(std::isnan(h.k4));
}

TEST(TerrainCoefficients, UnknownNeighbourBehindTheFootLeavesK3Defined) {
  HeightGrid map = flatMap(5, 5);
  map(1, 1) = kNaN;  // south-west of (2, 2)
  // A foot moving north-east uses SE, E, NE, N, NW; one moving south-west uses SW.
  const Eigen::Vector3d north_east(1.0, 1.0, -1.0);
  EXPECT_TRUE(std::isnan(coefficientK1(map, {2, 2})));
  EXPECT_NEAR(coefficientK3(map, {2, 2}, north_east),
              angleBetween(north_east, Eigen::Vector3d::UnitZ()), kAngleTolerance);
  EXPECT_TRUE(std::isnan(coefficientK3(map, {2, 2}, {-1.0, -1.0, -1.0})));
}

TEST(TerrainCoefficients, BorderCellsHaveNoK1K2AndCellsOffTheMapNothing) {
  std::mt19937 rng(kSeed + 4);
  const HeightGrid map = roughMap(6, 5, rng);
  for (int i = 0; i < map.rows(); ++i) {
    for (int j = 0; j < map.cols(); ++j) {
      const bool border = i == 0 || j == 0 || i == map.rows() - 1 || j == map.cols() - 1;
      const TerrainCoefficients k = computeCoefficients(map, {i, j}, {0, 0, -1}, {0, 0});
      EXPECT_EQ(std::isnan(k.k1), border) << i << "," << j;
      EXPECT_EQ(std::isnan(k.k2), border) << i << "," << j;
      EXPECT_EQ(std::isnan(k.k3), border) << i << "," << j;  // vertical f: all 8 needed
      EXPECT_FALSE(std::isnan(k.k4));
    }
  }
  for (CellIndex outside : {CellIndex{-1, 2}, CellIndex{6, 0}, CellIndex{2, 5}}) {
    const TerrainCoefficients k = computeCoefficients(map, outside, {0, 0, -1}, {0, 0});
    EXPECT_TRUE(std::isnan(k.k1) && std::isnan(k.k2) && std::isnan(k.k3) && std::isnan(k.k4));
  }
  // A bottom-row cell with a foot moving north needs only rows 0 and 1.
  EXPECT_FALSE(std::isnan(coefficientK3(map, {0, 2}, {0.0, 1.0, -1.0})));
}

// ---------------------------------------------------------------------------
// Window and map paths against the single-cell functions and the oracle.

struct RandomCase {
  HeightGrid map;
  Eigen::Vector3d f;
  Eigen::Vector2d nominal;
};

// A rough map with a few unknown cells, a random foot direction (every
// fifth one vertical) and a nominal foothold somewhere over the map.
RandomCase randomCase(std::mt19937& rng, int trial) {
  RandomCase c{roughMap(23, 31, rng), randomDirection(rng), {}};
  if (trial % 5 == 0) c.f = {0, 0, -1};
  std::uniform_int_distribution<int> row(0, c.map.rows() - 1), col(0, c.map.cols() - 1);
  for (int n = 0; n < 6; ++n)
    c.map(row(rng), col(rng)) = kNaN;
  const GridGeometry& g = c.map.geometry();
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  c.nominal = g.origin + Eigen::Vector2d(u(rng) * g.extent().x(), u(rng) * g.extent().y());
  return c;
}

TEST(TerrainCoefficients, SingleCellMatchesTheOracle) {
  std::mt19937 rng(kSeed + 5);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomCase c = randomCase(rng, trial);
    for (int i = -1; i <= c.map.rows(); ++i) {
      for (int j = -1; j <= c.map.cols(); ++j) {
        SCOPED_TRACE(::testing::Message() << "trial " << trial << " cell " << i << "," << j);
        expectSame(oracle(c.map, {i, j}, c.f, c.nominal),
                   computeCoefficients(c.map, {i, j}, c.f, c.nominal));
      }
    }
  }
}

TEST(TerrainCoefficients, WindowMatchesSingleCells) {
  std::mt19937 rng(kSeed + 6);
  FeatureWindow window;
  window.resize(15);
  for (int trial = 0; trial < 40; ++trial) {
    const RandomCase c = randomCase(rng, trial);
    computeWindowCoefficients(c.map, c.nominal, c.f, window);
    const GridGeometry& g = c.map.geometry();
    // The centre entry is the cell containing the nominal foothold (rounded
    // the same way off the map).
    const CellIndex centre = window.mapCell(7, 7);
    EXPECT_EQ(centre.col,
              static_cast<int>(std::floor((c.nominal.x() - g.origin.x()) / g.resolution + 0.5)));
    EXPECT_EQ(centre.row,
              static_cast<int>(std::floor((c.nominal.y() - g.origin.y()) / g.resolution + 0.5)));
    if (auto inside = cellContaining(g, c.nominal)) {
      EXPECT_EQ(*inside, centre);
    }
    for (int r = 0; r < window.size; ++r) {
      for (int col = 0; col < window.size; ++col) {
        const CellIndex cell = window.mapCell(r, col);
        const std::size_t n = static_cast<std::size_t>(r) * window.size + col;
        SCOPED_TRACE(::testing::Message()
                     << "trial " << trial << " cell " << cell.row << "," << cell.col);
        const TerrainCoefficients single = computeCoefficients(c.map, cell, c.f, c.nominal);
        expectSame(single, {window.k1[n], window.k2[n], window.k3[n], window.k4[n]}, 0.0);
        expectSame(g.contains(cell) ? c.map(cell) : kNaN, window.z[n], 0.0, "z");
      }
    }
  }
}

TEST(TerrainCoefficients, InteriorWindowsOfEverySizeMatchSingleCells) {
  // Windows well inside the map, with unknown cells in them, at sizes below,
  // at and above the largest one computed as a single block (21).
  std::mt19937 rng(kSeed + 9);
  HeightGrid map = roughMap(40, 40, rng);
  for (CellIndex unknown : {CellIndex{20, 20}, CellIndex{14, 25}, CellIndex{27, 11}}) {
    map(unknown) = kNaN;
  }
  const Eigen::Vector2d centre = cellCentre(map.geometry(), {20, 19});
  for (int size : {1, 3, 15, 21, 23, 35}) {
    FeatureWindow window;
    window.resize(size);
    for (const Eigen::Vector3d& f :
         {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-0.4, 0.9, -1), Eigen::Vector3d(1, 0, 0)}) {
      computeWindowCoefficients(map, centre, f, window);
      EXPECT_EQ(window.mapCell(size / 2, size / 2), (CellIndex{20, 19}));
      for (int r = 0; r < size; ++r) {
        for (int c = 0; c < size; ++c) {
          const CellIndex cell = window.mapCell(r, c);
          const std::size_t n = static_cast<std::size_t>(r) * size + c;
          SCOPED_TRACE(::testing::Message()
                       << "size " << size << " cell " << cell.row << "," << cell.col);
          expectIdentical(computeCoefficients(map, cell, f, centre),
                          {window.k1[n], window.k2[n], window.k3[n], window.k4[n]});
          expectSame(map(cell), window.z[n], 0.0, "z");
          expectSame(oracle(map, cell, f, centre),
                     {window.k1[n], window.k2[n], window.k3[n], window.k4[n]});
        }
      }
    }
  }
}

TEST(TerrainCoefficients, WindowPartlyOrWhollyOffTheMapHoldsNaNThere) {
  const HeightGrid map = flatMap(10, 10);
  FeatureWindow window;
  window.resize(5);
  // Nominal in cell (0, 9), the south-east corner: the window spans rows
  // −2..2 and columns 7..11, of which rows 0..2 × columns 7..9 are on the map.
  computeWindowCoefficients(map, cellCentre(map.geometry(), {0, 9}), {0, 0, -1}, window);
  EXPECT_EQ(window.first, (CellIndex{-2, 7}));
  int on_map = 0;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      const std::size_t n = static_cast<std::size_t>(r) * 5 + c;
      const bool inside = map.geometry().contains(window.mapCell(r, c));
      on_map += inside ? 1 : 0;
      EXPECT_EQ(std::isnan(window.z[n]), !inside);
      EXPECT_EQ(std::isnan(window.k4[n]), !inside);
      if (!inside) {
        EXPECT_TRUE(std::isnan(window.k1[n]) && std::isnan(window.k3[n]));
      }
    }
  }
  EXPECT_EQ(on_map, 9);
  // The centre is a corner cell: a vertical foot needs neighbours off the map.
  EXPECT_TRUE(std::isnan(window.k3[2 * 5 + 2]));

  // Far off the map: every entry NaN, no crash, the centre still by rounding.
  computeWindowCoefficients(map, {-1.0, 3.0}, {0, 0, -1}, window);
  EXPECT_EQ(window.mapCell(2, 2), (CellIndex{600, -200}));
  for (double v : window.k4)
    EXPECT_TRUE(std::isnan(v));
  computeWindowCoefficients(map, {1e30, -1e30}, {0, 0, -1}, window);
  for (double v : window.z)
    EXPECT_TRUE(std::isnan(v));
}

TEST(TerrainCoefficients, WindowCentreOnACellBoundaryTakesTheUpperCell) {
  // Cell j covers [x_j − res/2, x_j + res/2), on and off the map alike.
  const HeightGrid map = makeMap(4, 4, 0.25, {0.0, 0.0}, [](double, double) { return 0.0; });
  FeatureWindow window;
  window.resize(1);
  computeWindowCoefficients(map, {0.375, 0.125}, {0, 0, -1}, window);
  EXPECT_EQ(window.first, (CellIndex{1, 2}));
  EXPECT_EQ(window.first, *cellContaining(map.geometry(), {0.375, 0.125}));
  computeWindowCoefficients(map, {-0.625, -0.125}, {0, 0, -1}, window);
  EXPECT_EQ(window.first, (CellIndex{0, -2}));
}

TEST(TerrainCoefficients, WindowRejectsBadSizesAndUnsizedBuffers) {
  FeatureWindow window;
  EXPECT_THROW(window.resize(0), InputError);
  EXPECT_THROW(window.resize(-3), InputError);
  EXPECT_THROW(window.resize(14), InputError);
  EXPECT_NO_THROW(window.resize(1));
  EXPECT_EQ(window.k3.size(), 1u);
  const HeightGrid map = flatMap(5, 5);
  FeatureWindow unsized;
  EXPECT_THROW(computeWindowCoefficients(map, {0.01, 0.01}, {0, 0, -1}, unsized), InputError);
  window.resize(3);
  window.k2.pop_back();
  EXPECT_THROW(computeWindowCoefficients(map, {0.01, 0.01}, {0, 0, -1}, window), InputError);
  window.resize(3);
  EXPECT_THROW(computeWindowCoefficients(map, {kNaN, 0.01}, {0, 0, -1}, window), InputError);
  EXPECT_THROW(computeWindowCoefficients(HeightGrid{}, {0.0, 0.0}, {0, 0, -1}, window), InputError);
  // A 1 × 1 window is the cell itself.
  computeWindowCoefficients(map, {0.01, 0.01}, {0, 0, -1}, window);
  window.resize(1);
  computeWindowCoefficients(map, {0.01, 0.011}, {0, 0, -1}, window);
  EXPECT_EQ(window.first, (CellIndex{2, 2}));
  EXPECT_NEAR(window.k3[0], kPi, 1e-15);
}

TEST(TerrainCoefficients, MapMatchesSingleCells) {
  std::mt19937 rng(kSeed + 7);
  CoefficientMaps maps;
  for (int trial = 0; trial < 10; ++trial) {
    const RandomCase c = randomCase(rng, trial);
    computeMapCoefficients(c.map, c.f, c.nominal, maps);
    ASSERT_TRUE(maps.k3.geometry().sameAs(c.map.geometry()));
    for (int i = 0; i < c.map.rows(); ++i) {
      for (int j = 0; j < c.map.cols(); ++j) {
        SCOPED_TRACE(::testing::Message() << "trial " << trial << " cell " << i << "," << j);
        expectIdentical(computeCoefficients(c.map, {i, j}, c.f, c.nominal),
                        {maps.k1(i, j), maps.k2(i, j), maps.k3(i, j), maps.k4(i, j)});
      }
    }
  }
}

TEST(TerrainCoefficients, MapOutputIsReusedWhenTheGeometryMatches) {
  std::mt19937 rng(kSeed + 8);
  const HeightGrid map = roughMap(12, 9, rng);
  CoefficientMaps maps;
  computeMapCoefficients(map, {0, 0, -1}, {0, 0}, maps);
  const double* buffer = maps.k1.values().data();
  computeMapCoefficients(map, {1, 0, -1}, {0, 0}, maps);
  EXPECT_EQ(maps.k1.values().data(), buffer);
  const HeightGrid other = roughMap(9, 12, rng);
  computeMapCoefficients(other, {1, 0, -1}, {0, 0}, maps);
  EXPECT_EQ(maps.k4.rows(), 9);
  EXPECT_EQ(maps.k4.cols(), 12);
  EXPECT_THROW(computeMapCoefficients(HeightGrid{}, {0, 0, -1}, {0, 0}, maps), InputError);
  EXPECT_THROW(computeMapCoefficients(maps.k2, {0, 0, -1}, {0, 0}, maps), InputError);
}

TEST(TerrainCoefficients, TinyMapsAreAllBorder) {
  for (auto [rows, cols] : {std::pair{1, 1}, std::pair{2, 5}, std::pair{5, 2}}) {
    const HeightGrid map = flatMap(rows, cols);
    CoefficientMaps maps;
    computeMapCoefficients(map, {0, 0, -1}, {0, 0}, maps);
    for (double v : maps.k1.values())
      EXPECT_TRUE(std::isnan(v));
    for (double v : maps.k4.values())
      EXPECT_FALSE(std::isnan(v));
    FeatureWindow window;
    window.resize(3);
    computeWindowCoefficients(map, {0, 0}, {0, 0, -1}, window);
    for (double v : window.k2)
      EXPECT_TRUE(std::isnan(v));
  }
}

}  // namespace
}  // namespace foothold
