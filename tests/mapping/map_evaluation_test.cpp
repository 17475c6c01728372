#include "foothold/mapping/map_evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

GridGeometry line(int cols) {
  GridGeometry g;
  g.rows = 1;
  g.cols = cols;
  return g;
}

TEST(MapEvaluation, ErrorsOverKnownCellsMatchHandComputedValues) {
  HeightGrid truth(line(22), 0.0);
  HeightGrid map(line(22), kNaN);
  // Twenty known cells with errors 0.001 … 0.020, one unknown, one where the truth is unknown.
  for (int j = 0; j < 20; ++j)
    map(0, j) = 0.001 * (j + 1);
  truth(0, 21) = kNaN;
  map(0, 21) = 5.0;
  const MapErrorStats stats = compareWithTruth(map, truth);
  EXPECT_EQ(stats.compared_cells, 20u);
  double squares = 0.0;
  for (int j = 1; j <= 20; ++j)
    squares += 1e-6 * j * j;
  EXPECT_NEAR(stats.rms_error, std::sqrt(squares / 20.0), 1e-15);
  EXPECT_NEAR(stats.max_error, 0.020, 1e-15);
  EXPECT_NEAR(stats.p95_error, 0.019, 1e-15);  // 19th of 20 by nearest rank
  EXPECT_NEAR(stats.mean_error, 0.0105, 1e-15);

  Grid<std::uint8_t> mask(line(22), 0);
  mask(0, 0) = 1;
  mask(0, 20) = 1;
  EXPECT_EQ(compareWithTruth(map, truth, &mask).compared_cells, 1u);
  EXPECT_DOUBLE_EQ(knownFraction(map, mask), 0.5);
}

TEST(MapEvaluation, NothingToCompareGivesNaN) {
  const HeightGrid truth(line(3), 0.0);
  const HeightGrid map(line(3), kNaN);
  EXPECT_TRUE(std::isnan(compareWithTruth(map, truth).rms_error));
  EXPECT_TRUE(std::isnan(knownFraction(map, Grid<std::uint8_t>(line(3), 0))));
}

TEST(MapEvaluation, RejectsGridsOfDifferentShape) {
  EXPECT_THROW((void)compareWithTruth(HeightGrid(line(3), 0.0), HeightGrid(line(4), 0.0)),
               InputError);
  EXPECT_THROW((void)knownFraction(HeightGrid(line(3), 0.0), Grid<std::uint8_t>(line(4), 0)),
               InputError);
}

}  // namespace
}  // namespace foothold
