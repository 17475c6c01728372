#include "foothold/terrain/stepping_stones.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

TEST(SteppingStones, StonesAndGapsStayInTheirRangesAndFillTheGrid) {
  const GridGeometry g = terrainGeometry({0.6, 0.5});
  SteppingStonesParams params;
  params.side_min = 0.05;
  params.side_max = 0.07;
  params.gap_min = 0.012;
  params.gap_max = 0.028;
  const SteppingStones field = generateSteppingStones(g, params, 4);
  ASSERT_GT(field.stones.size(), 30u);
  double top_sum = 0.0;
  for (const SteppingStone& s : field.stones) {
    const Eigen::Vector2d side = s.high - s.low;
    EXPECT_GE(side.minCoeff(), params.side_min - 1e-12);
    EXPECT_LE(side.maxCoeff(), params.side_max + 1e-12);
    EXPECT_LE(std::abs(s.top), params.top_amplitude);
    top_sum += s.top;
  }
  EXPECT_NEAR(field.mean_top, top_sum / field.stones.size(), 1e-15);
  EXPECT_NEAR(field.floor, field.mean_top - params.gap_depth, 1e-15);
  // Facing stones (overlapping in y, next to each other in x) leave a gap in range.
  int facing = 0;
  for (const SteppingStone& a : field.stones) {
    for (const SteppingStone& b : field.stones) {
      const bool overlap_y = a.low.y() < b.high.y() && b.low.y() < a.high.y();
      const double gap = b.low.x() - a.high.x();
      if (!overlap_y || gap < 0.0 || gap > 0.05) continue;
      ++facing;
      EXPECT_GE(gap, params.gap_min - 1e-12);
      EXPECT_LE(gap, params.gap_max + 1e-12);
    }
  }
  EXPECT_GT(facing, 20);
  // Every cell is a stone top or the floor, and the corners of the grid are
  // stones or gaps like anywhere else (nothing is cleared).
  for (double z : field.heights.values()) {
    const bool on_stone = std::any_of(field.stones.begin(), field.stones.end(),
                                      [z](const SteppingStone& s) { return s.top == z; });
    ASSERT_TRUE(on_stone || z == field.floor) << z;
  }
}

TEST(SteppingStones, BadParametersAreInputErrors) {
  const GridGeometry g = terrainGeometry({0.2, 0.2});
  const auto fails = [&](auto change) {
    SteppingStonesParams params;
    change(params);
    EXPECT_THROW((void)generateSteppingStones(g, params, 1), InputError);
  };
  fails([](SteppingStonesParams& p) { p.side_min = 0.0; });
  fails([](SteppingStonesParams& p) { p.side_max = 0.03; });
  fails([](SteppingStonesParams& p) { p.gap_min = -0.01; });
  fails([](SteppingStonesParams& p) { p.gap_max = 0.005; });
  fails([](SteppingStonesParams& p) { p.gap_depth = p.top_amplitude; });
  fails([](SteppingStonesParams& p) { p.top_amplitude = std::nan(""); });
}

}  // namespace
}  // namespace foothold
