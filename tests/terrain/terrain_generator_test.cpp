#include "foothold/terrain/terrain_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "foothold/core/error.hpp"
#include "foothold/terrain/ground_primitive.hpp"

namespace foothold {
namespace {

TEST(TerrainGeometry, CellCentresSpanTheSizeFromTheOrigin) {
  const GridGeometry g = terrainGeometry({0.5, 0.3}, 0.005, {1.0, -2.0});
  EXPECT_EQ(g.cols, 101);
  EXPECT_EQ(g.rows, 61);
  EXPECT_EQ(cellCentre(g, {0, 0}), Eigen::Vector2d(1.0, -2.0));
  const Eigen::Vector2d last = cellCentre(g, {g.rows - 1, g.cols - 1});
  EXPECT_NEAR(last.x(), 1.5, 1e-12);
  EXPECT_NEAR(last.y(), -1.7, 1e-12);
  EXPECT_NEAR(gridCentre(g).x(), 1.25, 1e-12);
  EXPECT_NEAR(gridCentre(g).y(), -1.85, 1e-12);
}

TEST(TerrainGeometry, SizeIsRoundedToWholeCells) {
  const GridGeometry g = terrainGeometry({0.5012, 0.4989}, 0.005);
  EXPECT_EQ(g.cols, 101);
  EXPECT_EQ(g.rows, 101);
}

TEST(TerrainGeometry, BadValuesAreInputErrors) {
  EXPECT_THROW((void)terrainGeometry({1.0, 1.0}, -0.005), InputError);
  EXPECT_THROW((void)terrainGeometry({1.0, 1.0}, 0.0), InputError);
  EXPECT_THROW((void)terrainGeometry({1.0, 1.0}, std::nan("")), InputError);
  EXPECT_THROW((void)terrainGeometry({0.0, 1.0}), InputError);
  EXPECT_THROW((void)terrainGeometry({1.0, -1.0}), InputError);
  EXPECT_THROW((void)terrainGeometry({0.001, 1.0}), InputError) << "smaller than one cell";
  EXPECT_THROW((void)terrainGeometry({1e6, 1e6}), InputError) << "too many cells";
  EXPECT_THROW((void)terrainGeometry({1e300, 1.0}, 1e-300), InputError) << "no int overflow";
  EXPECT_THROW((void)terrainGeometry({1.0, 1.0}, 0.005, {std::nan(""), 0.0}), InputError);
}

TEST(GenerateTerrain, EveryKindHasItsDefaultSizeAndFiniteHeights) {
  for (TerrainKind kind : kAllTerrainKinds) {
    TerrainRequest request;
    request.kind = kind;
    const HeightGrid grid = generateTerrain(request);
    const Eigen::Vector2d size = defaultTerrainSize(kind);
    EXPECT_EQ(grid.cols(), static_cast<int>(std::lround(size.x() / 0.005)) + 1) << toString(kind);
    EXPECT_EQ(grid.rows(), static_cast<int>(std::lround(size.y() / 0.005)) + 1) << toString(kind);
    EXPECT_EQ(grid.resolution(), kDefaultTerrainResolution);
    for (double z : grid.values())
      ASSERT_TRUE(std::isfinite(z)) << toString(kind);
    const auto [low, high] = std::minmax_element(grid.values().begin(), grid.values().end());
    if (kind == TerrainKind::kFlat) {
      EXPECT_EQ(*low, 0.0);
      EXPECT_EQ(*high, 0.0);
    } else {
      EXPECT_GT(*high - *low, 0.01) << toString(kind);
    }
  }
  EXPECT_EQ(defaultTerrainSize(TerrainKind::kHill), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(defaultTerrainSize(TerrainKind::kRocky), Eigen::Vector2d(1.5, 1.5));
  EXPECT_EQ(defaultTerrainSize(TerrainKind::kRough), Eigen::Vector2d(2.0, 2.0));
}

TEST(GenerateTerrain, PrimitiveKnobsReachThePrimitive) {
  TerrainRequest request;
  request.kind = TerrainKind::kHole;
  request.size = Eigen::Vector2d(0.2, 0.2);
  request.height = 0.035;
  request.centre = Eigen::Vector2d(0.05, 0.15);
  request.feature_size = 0.01;
  const HeightGrid grid = generateTerrain(request);
  EXPECT_EQ(grid(30, 10), -0.035);  // (0.05, 0.15)
  EXPECT_EQ(grid(30, 12), -0.035);  // r = 1 cm: on the rim
  EXPECT_EQ(grid(30, 13), 0.0);
  EXPECT_EQ(grid(20, 20), 0.0);  // the grid centre is outside this pit

  TerrainRequest slope;
  slope.kind = TerrainKind::kSlope;
  slope.yaw = std::numbers::pi / 2;
  slope.height = 0.04;
  const HeightGrid ramp = generateTerrain(slope);
  EXPECT_NEAR(ramp(51, 50) - ramp(49, 50), 2 * 0.005 * 0.04 / 0.08, 1e-12);
  EXPECT_NEAR(ramp(50, 51) - ramp(50, 49), 0.0, 1e-12);
}

TEST(GenerateTerrain, RoughHeightIsItsAmplitudeAndSeedMatters) {
  TerrainRequest request;
  request.kind = TerrainKind::kRough;
  request.size = Eigen::Vector2d(0.5, 0.5);
  request.height = 0.02;
  request.seed = 9;
  const HeightGrid a = generateTerrain(request);
  EXPECT_NEAR(*std::max_element(a.values().begin(), a.values().end()), 0.02, 1e-15);
  request.seed = 10;
  const HeightGrid b = generateTerrain(request);
  EXPECT_FALSE(std::equal(a.values().begin(), a.values().end(), b.values().begin()));
}

TEST(GenerateTerrain, KnobsAKindDoesNotTakeAreInputErrors) {
  auto expectRefused = [](TerrainRequest request, const std::string& knob) {
    try {
      (void)generateTerrain(request);
      ADD_FAILURE() << knob << " accepted for " << toString(request.kind);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(knob), std::string::npos) << e.what();
    }
  };
  TerrainRequest rocky;
  rocky.kind = TerrainKind::kRocky;
  rocky.height = 0.1;
  expectRefused(rocky, "height");
  rocky = {};
  rocky.kind = TerrainKind::kRocky;
  rocky.yaw = 0.1;
  expectRefused(rocky, "yaw");
  TerrainRequest rough;
  rough.kind = TerrainKind::kRough;
  rough.centre = Eigen::Vector2d(0.1, 0.1);
  expectRefused(rough, "centre");
}

TEST(GenerateTerrain, OutOfRangeHeightIsAnInputError) {
  TerrainRequest request;
  request.kind = TerrainKind::kRidge;
  request.height = 0.05;
  EXPECT_THROW((void)generateTerrain(request), InputError);
  request.height = -0.01;
  EXPECT_THROW((void)generateTerrain(request), InputError);
  request.kind = TerrainKind::kStairs;
  request.height = -0.01;
  EXPECT_THROW((void)generateTerrain(request), InputError);
}

}  // namespace
}  // namespace foothold
