#include "foothold/terrain/rough_terrain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

constexpr std::uint64_t kSeed = 42;

double maxOf(const HeightGrid& g) {
  return *std::max_element(g.values().begin(), g.values().end());
}
double minOf(const HeightGrid& g) {
  return *std::min_element(g.values().begin(), g.values().end());
}

TEST(RoughTerrain, HeightsSpanExactlyZeroToTheAmplitude) {
  const GridGeometry geometry = terrainGeometry({1.0, 0.6});
  for (double amplitude : {0.01, 0.03, 0.05}) {
    RoughTerrainParams params;
    params.amplitude = amplitude;
    const HeightGrid grid = generateRoughTerrain(geometry, params, kSeed);
    ASSERT_EQ(grid.rows(), 121);
    ASSERT_EQ(grid.cols(), 201);
    for (double z : grid.values()) {
      ASSERT_TRUE(std::isfinite(z));
      ASSERT_GE(z, 0.0);
      ASSERT_LE(z, amplitude);
    }
    EXPECT_NEAR(minOf(grid), 0.0, 1e-15);
    EXPECT_NEAR(maxOf(grid), amplitude, 1e-15);
  }
}

TEST(RoughTerrain, SameSeedGivesTheSameGridAndOtherSeedsDiffer) {
  const GridGeometry geometry = terrainGeometry({0.5, 0.5});
  const RoughTerrainParams params;
  const HeightGrid a = generateRoughTerrain(geometry, params, kSeed);
  const HeightGrid b = generateRoughTerrain(geometry, params, kSeed);
  const HeightGrid c = generateRoughTerrain(geometry, params, kSeed + 1);
  ASSERT_TRUE(std::equal(a.values().begin(), a.values().end(), b.values().begin()));
  double largest_difference = 0.0;
  for (std::size_t k = 0; k < a.values().size(); ++k) {
    largest_difference = std::max(largest_difference, std::abs(a.values()[k] - c.values()[k]));
  }
  EXPECT_GT(largest_difference, 0.3 * params.amplitude);
}

TEST(RoughTerrain, BumpsAreSmoothAtTheCellScaleButVaryAtTheFeatureScale) {
  // The finest octave has a lattice of feature_length / 4 = 2 cm = 4 cells, so
  // neighbouring cells differ little, while cells a feature length apart are
  // nearly independent.
  const RoughTerrainParams params;
  const HeightGrid grid = generateRoughTerrain(terrainGeometry({1.0, 1.0}), params, kSeed);
  double neighbour = 0.0, distant = 0.0;
  int n = 0;
  for (int i = 0; i + 16 < grid.rows(); ++i) {
    for (int j = 0; j + 16 < grid.cols(); ++j) {
      neighbour += std::abs(grid(i, j + 1) - grid(i, j));
      distant += std::abs(grid(i, j + 16) - grid(i, j));
      ++n;
    }
  }
  neighbour /= n;
  distant /= n;
  EXPECT_LT(neighbour, 0.1 * params.amplitude);
  EXPECT_GT(distant, 4.0 * neighbour);
}

TEST(RoughTerrain, BadParametersAreInputErrors) {
  const GridGeometry geometry = terrainGeometry({0.2, 0.2});
  auto expectError = [&](RoughTerrainParams params) {
    EXPECT_THROW((void)generateRoughTerrain(geometry, params, kSeed), InputError);
  };
  RoughTerrainParams p;
  p.amplitude = 0.0;
  expectError(p);
  p.amplitude = 0.6;
  expectError(p);
  p = {};
  p.feature_length = -0.1;
  expectError(p);
  p = {};
  p.octaves = 0;
  expectError(p);
  p.octaves = 9;
  expectError(p);
  p = {};
  p.persistence = 0.0;
  expectError(p);
  p.persistence = 1.5;
  expectError(p);
  p = {};
  p.feature_length = 1e-9;  // an absurd lattice is refused, not allocated
  expectError(p);
}

TEST(RoughTerrain, ASingleCellIsLevel) {
  GridGeometry one;
  one.rows = 1;
  one.cols = 1;
  const HeightGrid grid = generateRoughTerrain(one, {}, kSeed);
  EXPECT_EQ(grid(0, 0), 0.0);
}

}  // namespace
}  // namespace foothold
