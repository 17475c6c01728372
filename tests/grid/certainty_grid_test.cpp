#include "foothold/grid/certainty_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

GridGeometry twoByThree() {
  GridGeometry g;
  g.rows = 2;
  g.cols = 3;
  g.resolution = 0.01;
  return g;
}

TEST(CertaintyFromValues, KeepsCountsAndGeometryAndReadsNaNAsUnknown) {
  Grid<double> values(twoByThree(), 0.0);
  values(0, 1) = 3.0;
  values(1, 0) = 255.0;
  values(1, 2) = std::numeric_limits<double>::quiet_NaN();
  const CertaintyGrid counts = certaintyFromValues(values, "test");
  EXPECT_TRUE(counts.geometry().sameAs(values.geometry()));
  EXPECT_EQ(counts(0, 0), 0);
  EXPECT_EQ(counts(0, 1), 3);
  EXPECT_EQ(counts(1, 0), 255);
  EXPECT_EQ(counts(1, 2), 0);
}

TEST(CertaintyFromValues, RejectsWhatNoMapCouldHaveCountedNamingTheCell) {
  for (const double bad : {-1.0, 2.5, 256.0, std::numeric_limits<double>::infinity()}) {
    Grid<double> values(twoByThree(), 1.0);
    values(1, 2) = bad;
    try {
      (void)certaintyFromValues(values, "certainty.csv");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("certainty.csv"), std::string::npos) << what;
      EXPECT_NE(what.find("row 1, col 2"), std::string::npos) << what;
    }
  }
}

TEST(CertaintyFromValues, RoundTripsThroughValuesAndChecksTheSize) {
  CertaintyGrid counts(twoByThree(), 0);
  counts(0, 2) = 7;
  counts(1, 1) = 200;
  const Grid<double> values = certaintyAsValues(counts);
  EXPECT_EQ(values(0, 2), 7.0);
  EXPECT_EQ(values(1, 1), 200.0);
  EXPECT_EQ(certaintyFromValues(values, "test").values()[2], 7);
  CertaintyGrid wrong(twoByThree(), 0);
  const double five[5] = {0, 0, 0, 0, 0};
  EXPECT_THROW(assignCertainty(five, wrong, "test"), InputError);
}

}  // namespace
}  // namespace foothold
