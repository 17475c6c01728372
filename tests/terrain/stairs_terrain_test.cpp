#include "foothold/terrain/stairs_terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

TEST(StairsTerrain, HeightsAreWholeStepsAlongTheAscent) {
  // 2 x 1 m, centre (1.0, 0.5); 5 treads of 0.1 m from x = 0.75 to 1.25.
  const GridGeometry g = terrainGeometry({2.0, 1.0});
  StairsParams params;
  const HeightGrid grid = generateStairsTerrain(g, params);
  const auto heightAtX = [&](double x) {
    const auto cell = cellContaining(g, {x, 0.3});
    return grid(*cell);
  };
  EXPECT_EQ(heightAtX(0.2), 0.0);
  EXPECT_EQ(heightAtX(0.745), 0.0);
  EXPECT_NEAR(heightAtX(0.75), 0.03, 1e-12) << "a riser belongs to the higher step";
  EXPECT_NEAR(heightAtX(0.90), 0.06, 1e-12);
  EXPECT_NEAR(heightAtX(1.0), 0.09, 1e-12);
  EXPECT_NEAR(heightAtX(1.245), 0.15, 1e-12);
  EXPECT_NEAR(heightAtX(1.9), 0.15, 1e-12);
  std::set<long> levels;
  for (double z : grid.values())
    levels.insert(std::lround(z / params.rise));
  EXPECT_EQ(levels, (std::set<long>{0, 1, 2, 3, 4, 5}));
}

TEST(StairsTerrain, YawTurnsTheAscent) {
  const GridGeometry g = terrainGeometry({1.0, 1.0});
  StairsParams params;
  params.yaw = std::numbers::pi / 2;  // ascending along +y
  params.steps = 2;
  params.tread = 0.2;
  const HeightGrid grid = generateStairsTerrain(g, params);
  // Centre (0.5, 0.5): risers at y = 0.3 and 0.5.
  for (int j : {0, 100, 200}) {
    EXPECT_EQ(grid(50, j), 0.0);             // y = 0.25
    EXPECT_NEAR(grid(80, j), 0.03, 1e-12);   // y = 0.40
    EXPECT_NEAR(grid(150, j), 0.06, 1e-12);  // y = 0.75
  }
}

TEST(StairsTerrain, BadParametersAreInputErrors) {
  const GridGeometry g = terrainGeometry({0.5, 0.5});
  StairsParams p;
  p.rise = 0.0;
  EXPECT_THROW((void)generateStairsTerrain(g, p), InputError);
  p = {};
  p.tread = -0.1;
  EXPECT_THROW((void)generateStairsTerrain(g, p), InputError);
  p = {};
  p.steps = 0;
  EXPECT_THROW((void)generateStairsTerrain(g, p), InputError);
  p = {};
  p.yaw = std::nan("");
  EXPECT_THROW((void)generateStairsTerrain(g, p), InputError);
}

}  // namespace
}  // namespace foothold
