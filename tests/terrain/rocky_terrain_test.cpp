#include "foothold/terrain/rocky_terrain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

constexpr std::uint64_t kSeed = 3;

GridGeometry defaultRockyGeometry() {
  return terrainGeometry(defaultTerrainSize(TerrainKind::kRocky));
}

double maxOf(const HeightGrid& g) {
  return *std::max_element(g.values().begin(), g.values().end());
}

TEST(RockyTerrain, DefaultAreaIsAtLeastOneAndAHalfMetresSquare) {
  const GridGeometry g = defaultRockyGeometry();
  EXPECT_GE((g.cols - 1) * g.resolution, 1.5 - 1e-12);
  EXPECT_GE((g.rows - 1) * g.resolution, 1.5 - 1e-12);
  const RockyTerrain scene = generateRockyTerrain(g, {}, kSeed);
  EXPECT_TRUE(scene.heights.geometry().sameAs(g));
  for (double z : scene.heights.values())
    ASSERT_TRUE(std::isfinite(z));
}

TEST(RockyTerrain, PathIsThePapersWalkFromAStartNearTheLowXEnd) {
  const RockyTerrain scene = generateRockyTerrain(defaultRockyGeometry(), {}, kSeed);
  ASSERT_EQ(scene.path.size(), 4u);
  EXPECT_NEAR(scene.start.x(), 0.25, 1e-12);
  EXPECT_NEAR(scene.start.y(), 0.75, 1e-12);
  EXPECT_EQ(scene.path.front(), scene.start);
  const Eigen::Vector2d forward = scene.path[1] - scene.path[0];
  const Eigen::Vector2d left = scene.path[2] - scene.path[1];
  const Eigen::Vector2d ahead = scene.path[3] - scene.path[2];
  EXPECT_NEAR(forward.x(), 0.5, 1e-12);
  EXPECT_NEAR(forward.y(), 0.0, 1e-12);
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 0.06, 1e-12);
  EXPECT_NEAR(ahead.norm(), 0.1, 1e-12);
  EXPECT_NEAR(std::atan2(ahead.y(), ahead.x()), std::numbers::pi / 4, 1e-12);
}

TEST(RockyTerrain, TallRocksStandBesideAWalkableCorridor) {
  const RockyTerrainParams params;
  const GridGeometry geometry = defaultRockyGeometry();
  // The path and start depend on the geometry only, so the distance of every
  // cell to them is computed once for all seeds.
  const RockyTerrain first = generateRockyTerrain(geometry, params, 1);
  std::vector<double> path_distance, start_distance;
  for (int i = 0; i < geometry.rows; ++i) {
    for (int j = 0; j < geometry.cols; ++j) {
      const Eigen::Vector2d xy = cellCentre(geometry, {i, j});
      path_distance.push_back(distanceToPath(first.path, xy));
      start_distance.push_back((xy - first.start).norm());
    }
  }
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const RockyTerrain scene = generateRockyTerrain(geometry, params, seed);
    ASSERT_EQ(scene.path, first.path);
    const auto z = scene.heights.values();
    const double highest = maxOf(scene.heights);
    EXPECT_GT(highest, 0.13) << seed;
    EXPECT_NEAR(highest, 0.15, 1e-12) << "the tallest boulder's peak is on a cell centre";

    double corridor_max = 0.0, start_max = 0.0, highest_distance = 0.0;
    for (std::size_t k = 0; k < z.size(); ++k) {
      if (path_distance[k] <= params.corridor_half_width)
        corridor_max = std::max(corridor_max, z[k]);
      if (z[k] == highest) highest_distance = path_distance[k];
      if (start_distance[k] <= params.start_clear_radius) start_max = std::max(start_max, z[k]);
    }
    // Only obstacles of the paper's 6.5 cm inside the corridor, and the
    // highest of them is there to be stepped over.
    EXPECT_LE(corridor_max, params.corridor_max_height) << seed;
    EXPECT_NEAR(corridor_max, params.corridor_max_height, 1e-12) << seed;
    EXPECT_LT(corridor_max, 0.5 * highest) << seed;
    // The robot passes by the highest rock: its peak is beside the corridor,
    // at most a boulder radius plus the beside band from the corridor's edge.
    const RockClass& boulders = params.rock_classes.front();
    EXPECT_GT(highest_distance, params.corridor_half_width) << seed;
    EXPECT_LE(highest_distance,
              params.corridor_half_width + boulders.radius_max + params.beside_band)
        << seed;
    // The start area holds only the low ground field.
    EXPECT_LE(start_max, params.ground.amplitude) << seed;
  }
}

TEST(RockyTerrain, RocksFollowTheirClassesPlacementRules) {
  const RockyTerrainParams params;
  const RockyTerrain scene = generateRockyTerrain(defaultRockyGeometry(), params, kSeed);
  std::vector<int> counts(params.rock_classes.size(), 0);
  for (const Rock& rock : scene.rocks) {
    const RockClass& rc = params.rock_classes.at(static_cast<std::size_t>(rock.rock_class));
    ++counts[static_cast<std::size_t>(rock.rock_class)];
    EXPECT_GE(rock.height, rc.height_min);
    EXPECT_LE(rock.height, rc.height_max);
    EXPECT_GE(rock.semi_major, rc.radius_min);
    EXPECT_LE(rock.semi_major, rc.radius_max);
    EXPECT_LE(rock.semi_minor, rock.semi_major);
    EXPECT_GE(rock.semi_minor, params.min_aspect * rock.semi_major - 1e-12);
    const double gap =
        distanceToPath(scene.path, rock.centre) - rock.semi_major - params.corridor_half_width;
    switch (rc.placement) {
      case RockPlacement::kBesideCorridor:
        EXPECT_GE(gap, 0.0);
        EXPECT_LE(gap, params.beside_band);
        break;
      case RockPlacement::kOutsideCorridor:
        EXPECT_GE(gap, 0.0);
        break;
      case RockPlacement::kInsideCorridor:
        EXPECT_LE(distanceToPath(scene.path, rock.centre), params.corridor_half_width);
        break;
      case RockPlacement::kAnywhere:
        break;
    }
    EXPECT_GE((rock.centre - scene.start).norm(), params.start_clear_radius + rock.semi_major);
  }
  for (std::size_t k = 0; k < counts.size(); ++k) {
    EXPECT_EQ(counts[k], params.rock_classes[k].count) << "class " << k;
  }
}

TEST(RockyTerrain, SameSeedSameSceneOtherSeedOtherScene) {
  const RockyTerrain a = generateRockyTerrain(defaultRockyGeometry(), {}, kSeed);
  const RockyTerrain b = generateRockyTerrain(defaultRockyGeometry(), {}, kSeed);
  const RockyTerrain c = generateRockyTerrain(defaultRockyGeometry(), {}, kSeed + 1);
  EXPECT_TRUE(
      std::equal(a.heights.values().begin(), a.heights.values().end(), b.heights.values().begin()));
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.heights.values().size(); ++k) {
    if (a.heights.values()[k] != c.heights.values()[k]) ++differing;
  }
  EXPECT_GT(differing, a.heights.values().size() / 2);
}

TEST(RockyTerrain, AGridTooSmallForTheCorridorIsAnInputError) {
  EXPECT_THROW((void)generateRockyTerrain(terrainGeometry({1.0, 1.0}), {}, kSeed), InputError);
}

TEST(RockyTerrain, InconsistentParametersAreInputErrors) {
  const GridGeometry g = defaultRockyGeometry();
  RockyTerrainParams p;
  p.rock_classes.push_back({.count = 1,
                            .height_min = 0.05,
                            .height_max = 0.10,
                            .radius_min = 0.02,
                            .radius_max = 0.03,
                            .placement = RockPlacement::kAnywhere});
  EXPECT_THROW((void)generateRockyTerrain(g, p, kSeed), InputError)
      << "a 10 cm rock may not be allowed into the corridor";
  p = {};
  p.path = {{0.0, 0.0}};
  EXPECT_THROW((void)generateRockyTerrain(g, p, kSeed), InputError);
  p = {};
  p.corridor_half_width = -0.1;
  EXPECT_THROW((void)generateRockyTerrain(g, p, kSeed), InputError);
  p = {};
  p.rock_classes[0].height_max = 0.05;  // below its height_min
  EXPECT_THROW((void)generateRockyTerrain(g, p, kSeed), InputError);
  p = {};
  p.rock_classes[0].radius_max = 0.6;  // a boulder that cannot fit beside the corridor
  p.rock_classes[0].radius_min = 0.5;
  EXPECT_THROW((void)generateRockyTerrain(g, p, kSeed), InputError);
}

TEST(DistanceToPath, MatchesTheClosedFormForASegmentsAndCorners) {
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
  EXPECT_NEAR(distanceToPath(path, {0.5, 0.3}), 0.3, 1e-15);
  EXPECT_NEAR(distanceToPath(path, {-0.3, -0.4}), 0.5, 1e-15);  // beyond the first end
  EXPECT_NEAR(distanceToPath(path, {1.2, 0.5}), 0.2, 1e-15);
  EXPECT_NEAR(distanceToPath(path, {1.3, -0.4}), 0.5, 1e-15);  // outside the corner
  EXPECT_NEAR(distanceToPath(path, {0.9, 0.2}), 0.1, 1e-15);   // inside the corner
  EXPECT_TRUE(std::isinf(distanceToPath({}, {0.0, 0.0})));
}

}  // namespace
}  // namespace foothold
