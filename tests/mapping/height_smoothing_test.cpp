#include "foothold/mapping/height_smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

GridGeometry geometry(int rows = 30, int cols = 40) {
  GridGeometry g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = 0.005;
  g.origin = {0.1, -0.2};
  return g;
}

template <typename Height>
HeightGrid gridOf(const GridGeometry& g, Height&& height) {
  HeightGrid grid(g);
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d xy = cellCentre(g, {i, j});
      grid(i, j) = height(xy.x(), xy.y());
    }
  return grid;
}

CellBlock wholeGrid(const GridGeometry& g) {
  return {0, g.rows - 1, 0, g.cols - 1};
}

TEST(HeightSmoothing, KeepsEverySlopingPlaneExactly) {
  const GridGeometry g = geometry();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = coefficient(rng), b = coefficient(rng), c = 0.1 * coefficient(rng);
    const HeightGrid plane = gridOf(g, [&](double x, double y) { return a * x + b * y + c; });
    HeightGrid out(g, -1.0);
    smoothHeightsBinomial3(plane, out, wholeGrid(g));
    for (int i = 0; i < g.rows; ++i)
      for (int j = 0; j < g.cols; ++j)
        ASSERT_NEAR(out(i, j), plane(i, j), 1e-12) << "cell " << i << ", " << j;
  }
}

// The kernel (1 2 1)/4 has a variance of half a cell² per axis, so a parabola
// a·x² comes out raised by a·res²/2 wherever the mean is taken.
TEST(HeightSmoothing, RaisesAParabolaByTheKernelsVariance) {
  const GridGeometry g = geometry();
  const double a = 3.0;
  const HeightGrid parabola = gridOf(g, [&](double x, double) { return a * x * x; });
  HeightGrid out(g);
  smoothHeightsBinomial3(parabola, out, wholeGrid(g));
  const double lift = a * g.resolution * g.resolution / 2.0;
  for (int i = 1; i + 1 < g.rows; ++i)
    for (int j = 1; j + 1 < g.cols; ++j)
      ASSERT_NEAR(out(i, j) - parabola(i, j), lift, 1e-14);
  EXPECT_EQ(out(0, 5), parabola(0, 5));  // a border cell has no full neighbourhood
}

// Independent noise of σ leaves σ · √Σw² = σ · 6/16 after the mean.
TEST(HeightSmoothing, CutsIndependentNoiseToThreeEighths) {
  const GridGeometry g = geometry(200, 200);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.001);
  const HeightGrid noisy = gridOf(g, [&](double, double) { return noise(rng); });
  HeightGrid out(g);
  smoothHeightsBinomial3(noisy, out, wholeGrid(g));
  double sum_squares = 0.0;
  int cells = 0;
  for (int i = 1; i + 1 < g.rows; ++i)
    for (int j = 1; j + 1 < g.cols; ++j, ++cells)
      sum_squares += out(i, j) * out(i, j);
  EXPECT_NEAR(std::sqrt(sum_squares / cells), 0.001 * 6.0 / 16.0, 0.001 * 0.02);
}

TEST(HeightSmoothing, ACellBesideAnUnknownOneKeepsItsHeightAndUnknownStaysUnknown) {
  const GridGeometry g = geometry(10, 10);
  HeightGrid raw = gridOf(g, [](double x, double y) { return std::sin(40.0 * x) * y; });
  raw(4, 4) = std::nan("");
  HeightGrid out(g);
  smoothHeightsBinomial3(raw, out, wholeGrid(g));
  EXPECT_TRUE(std::isnan(out(4, 4)));
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) {
      if (di == 0 && dj == 0) continue;
      EXPECT_EQ(out(4 + di, 4 + dj), raw(4 + di, 4 + dj));
    }
  EXPECT_NE(out(7, 7), raw(7, 7));
}

TEST(HeightSmoothing, WritesOnlyTheBlockClippedToTheGrid) {
  const GridGeometry g = geometry(10, 12);
  const HeightGrid raw = gridOf(g, [](double x, double y) { return x * x + y * y * y; });
  HeightGrid out(g, 7.0);
  smoothHeightsBinomial3(raw, out, {-5, 3, 8, 40});
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) {
      const bool inside = i <= 3 && j >= 8;
      EXPECT_EQ(out(i, j) == 7.0, !inside) << "cell " << i << ", " << j;
    }
}

TEST(HeightSmoothing, RefusesAnotherGeometryAndNamesItsModes) {
  const HeightGrid raw(geometry(10, 10), 0.0);
  HeightGrid out(geometry(10, 11), 0.0);
  EXPECT_THROW(smoothHeightsBinomial3(raw, out, wholeGrid(raw.geometry())), InputError);
  EXPECT_EQ(parseCoefficientSmoothing("none"), CoefficientSmoothing::kNone);
  EXPECT_EQ(parseCoefficientSmoothing("binomial3"), CoefficientSmoothing::kBinomial3);
  EXPECT_EQ(coefficientSmoothingName(CoefficientSmoothing::kBinomial3), "binomial3");
  EXPECT_THROW((void)parseCoefficientSmoothing("gaussian"), InputError);
}

}  // namespace
}  // namespace foothold
