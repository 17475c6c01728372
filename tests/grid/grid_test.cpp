#include "foothold/grid/grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kTolerance = 1e-12;
constexpr unsigned kSeed = 20100503;

GridGeometry geometry(int rows, int cols, double res, double ox, double oy) {
  GridGeometry g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = res;
  g.origin = {ox, oy};
  return g;
}

TEST(GridGeometry, CellCentreFollowsTheDesignConvention) {
  const GridGeometry g = geometry(4, 6, 0.005, 1.0, -2.0);
  const Eigen::Vector2d c = cellCentre(g, {3, 5});
  EXPECT_NEAR(c.x(), 1.0 + 5 * 0.005, kTolerance);   // columns along x
  EXPECT_NEAR(c.y(), -2.0 + 3 * 0.005, kTolerance);  // rows along y
}

TEST(GridGeometry, CellContainingInvertsCellCentre) {
  const GridGeometry g = geometry(30, 40, 0.01, -0.2, 0.3);
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> jitter(-0.49, 0.49);
  for (int k = 0; k < 500; ++k) {
    const CellIndex c{static_cast<int>(rng() % 30), static_cast<int>(rng() % 40)};
    const Eigen::Vector2d p =
        cellCentre(g, c) + Eigen::Vector2d(jitter(rng), jitter(rng)) * g.resolution;
    const auto found = cellContaining(g, p);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(*found, c);
  }
}

TEST(GridGeometry, PointsOutsideHaveNoCell) {
  const GridGeometry g = geometry(10, 10, 0.1, 0.0, 0.0);
  EXPECT_FALSE(cellContaining(g, {-0.051, 0.0}).has_value());
  EXPECT_FALSE(cellContaining(g, {0.0, 0.951}).has_value());
  EXPECT_FALSE(cellContaining(g, {std::nan(""), 0.0}).has_value());
  EXPECT_TRUE(cellContaining(g, {-0.049, 0.949}).has_value());
}

TEST(GridGeometry, ValidateRejectsBadShapes) {
  EXPECT_THROW(geometry(0, 5, 0.01, 0, 0).validate(), InputError);
  EXPECT_THROW(geometry(5, 5, -0.01, 0, 0).validate(), InputError);
  EXPECT_THROW(geometry(5, 5, std::nan(""), 0, 0).validate(), InputError);
  EXPECT_THROW(geometry(100000, 100000, 0.01, 0, 0).validate(), InputError);
  EXPECT_THROW(geometry(5, 5, 0.01, std::numeric_limits<double>::infinity(), 0).validate(),
               InputError);
  EXPECT_NO_THROW(geometry(5, 5, 0.01, 0, 0).validate());
  // Absurd sizes: a 1 km cell, a map a million kilometres away, a map whose
  // far corner reaches beyond kMaxGridCoordinate.
  EXPECT_THROW(geometry(5, 5, 1000.0, 0, 0).validate(), InputError);
  EXPECT_THROW(geometry(5, 5, 0.01, 1e9, 0).validate(), InputError);
  EXPECT_THROW(geometry(5, 5, 100.0, 0, kMaxGridCoordinate - 100.0).validate(), InputError);
  EXPECT_NO_THROW(geometry(5, 5, kMaxGridResolution, -kMaxGridCoordinate, 0).validate());
}

TEST(Grid, CheckedAccessNamesTheIndex) {
  Grid<int> grid(geometry(3, 4, 0.01, 0, 0), 7);
  EXPECT_EQ(grid.at({2, 3}), 7);
  EXPECT_THROW((void)grid.at({3, 0}), std::out_of_range);
  EXPECT_THROW((void)grid.at({0, -1}), std::out_of_range);
}

TEST(Grid, ValuesAreRowMajor) {
  Grid<int> grid(geometry(3, 4, 0.01, 0, 0));
  grid(1, 2) = 42;
  EXPECT_EQ(grid.values()[1 * 4 + 2], 42);
}

TEST(InterpolateHeight, ReproducesAPlaneExactly) {
  // Bilinear interpolation is exact on planes: a closed-form check at random points.
  HeightGrid grid(geometry(20, 30, 0.02, -0.1, 0.2));
  const double a = 0.3, b = -0.7, c = 0.05;
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.cols(); ++j) {
      const Eigen::Vector2d p = cellCentre(grid.geometry(), {i, j});
      grid(i, j) = a * p.x() + b * p.y() + c;
    }
  }
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> ux(-0.1, -0.1 + 29 * 0.02), uy(0.2, 0.2 + 19 * 0.02);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    EXPECT_NEAR(interpolateHeight(grid, p), a * p.x() + b * p.y() + c, 1e-12);
  }
  // The far corner is inside the span.
  const Eigen::Vector2d corner = cellCentre(grid.geometry(), {19, 29});
  EXPECT_NEAR(interpolateHeight(grid, corner), a * corner.x() + b * corner.y() + c, 1e-12);
}

TEST(InterpolateHeight, NaNOutsideOrNextToUnknown) {
  HeightGrid grid(geometry(3, 3, 1.0, 0, 0), 1.0);
  grid(1, 1) = std::nan("");
  EXPECT_TRUE(std::isnan(interpolateHeight(grid, {0.5, 0.5})));
  EXPECT_TRUE(std::isnan(interpolateHeight(grid, {-0.1, 0.0})));
  EXPECT_DOUBLE_EQ(interpolateHeight(grid, {0.0, 0.0}), 1.0);  // exact hit, NaN weight 0
  EXPECT_DOUBLE_EQ(interpolateHeight(grid, {2.0, 0.5}), 1.0);
}

}  // namespace
}  // namespace foothold
