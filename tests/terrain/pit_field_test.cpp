#include "foothold/terrain/pit_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

TEST(PitField, PitsAreSeparateDiscsAtTheirDepth) {
  const GridGeometry g = terrainGeometry({0.5, 0.4});
  PitFieldParams params;
  params.coverage = 0.3;
  const PitField field = generatePitField(g, params, 5);
  ASSERT_GT(field.pits.size(), 20u);
  for (std::size_t a = 0; a < field.pits.size(); ++a) {
    const Pit& pa = field.pits[a];
    EXPECT_GE(2.0 * pa.radius, params.diameter_min);
    EXPECT_LE(2.0 * pa.radius, params.diameter_max);
    for (std::size_t b = a + 1; b < field.pits.size(); ++b) {
      const Pit& pb = field.pits[b];
      EXPECT_GE((pa.centre - pb.centre).norm(), pa.radius + pb.radius + params.min_wall);
    }
  }
  std::size_t in_pit = 0;
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      bool inside = false;
      for (const Pit& p : field.pits)
        inside = inside || (cellCentre(g, {i, j}) - p.centre).norm() < p.radius;
      ASSERT_EQ(field.heights(i, j), inside ? -params.depth : 0.0) << i << ", " << j;
      in_pit += inside ? 1 : 0;
    }
  }
  EXPECT_GE(static_cast<double>(in_pit) / g.cellCount(), params.coverage);
}

TEST(PitField, BadParametersAreInputErrors) {
  const GridGeometry g = terrainGeometry({0.2, 0.2});
  const auto fails = [&](auto change) {
    PitFieldParams params;
    change(params);
    EXPECT_THROW((void)generatePitField(g, params, 1), InputError);
  };
  fails([](PitFieldParams& p) { p.diameter_min = 0.0; });
  fails([](PitFieldParams& p) { p.diameter_max = 0.01; });
  fails([](PitFieldParams& p) { p.depth = -0.01; });
  fails([](PitFieldParams& p) { p.coverage = 0.5; });
  fails([](PitFieldParams& p) { p.min_wall = -0.001; });
  // Big pits with thick walls cannot reach the coverage: no endless loop.
  fails([](PitFieldParams& p) {
    p.coverage = 0.4;
    p.min_wall = 0.05;
  });
}

}  // namespace
}  // namespace foothold
