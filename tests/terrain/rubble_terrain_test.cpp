#include "foothold/terrain/rubble_terrain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

double fractionAbove(const HeightGrid& g, double z0) {
  const auto n =
      std::count_if(g.values().begin(), g.values().end(), [z0](double z) { return z > z0; });
  return static_cast<double>(n) / g.values().size();
}

TEST(Rubble, RocksCoverTheGroundUpToHalfTheirDiameterHigh) {
  const GridGeometry g = terrainGeometry({0.6, 0.5});
  RubbleParams params;
  params.coverage = 0.8;
  const HeightGrid grid = generateRubbleTerrain(g, params, 2);
  const double top = *std::max_element(grid.values().begin(), grid.values().end());
  EXPECT_LE(top, params.diameter_max * params.height_ratio_max + 1e-12);
  EXPECT_GT(top, 0.03);
  // Rock flanks fall to zero at the rim, so fewer cells than the footprints
  // rise above the ground field; most still do.
  EXPECT_GT(fractionAbove(grid, params.ground.amplitude), 0.6);
  for (double z : grid.values())
    ASSERT_TRUE(std::isfinite(z) && z >= 0.0);
  // More coverage, more rock.
  params.coverage = 0.3;
  const HeightGrid sparse = generateRubbleTerrain(g, params, 2);
  EXPECT_LT(fractionAbove(sparse, params.ground.amplitude),
            fractionAbove(grid, params.ground.amplitude) - 0.2);
}

TEST(Rubble, BadParametersAreInputErrors) {
  const GridGeometry g = terrainGeometry({0.2, 0.2});
  const auto fails = [&](auto change) {
    RubbleParams params;
    change(params);
    EXPECT_THROW((void)generateRubbleTerrain(g, params, 1), InputError);
  };
  fails([](RubbleParams& p) { p.diameter_min = 0.0; });
  fails([](RubbleParams& p) { p.diameter_max = 0.02; });
  fails([](RubbleParams& p) { p.height_ratio_max = 0.2; });
  fails([](RubbleParams& p) { p.min_aspect = 1.5; });
  fails([](RubbleParams& p) { p.coverage = 0.99; });
  fails([](RubbleParams& p) { p.ground.amplitude = 0.0; });
}

}  // namespace
}  // namespace foothold
