#include "foothold/mapping/heightfield_raycaster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"
#include "mapping/test_terrains.hpp"

namespace foothold {
namespace {

constexpr double kExact = 1e-12;  // [m] closed form vs march on planar terrain

TEST(HeightfieldRaycaster, FirstHitOnFlatPlaneMatchesClosedForm) {
  const HeightGrid terrain = test::planeTerrain(100, 100, 0.005, 0.0, 0.0, 0.02);
  const HeightfieldRaycaster caster(terrain);
  const Eigen::Vector3d origin(0.1, 0.2, 0.3);
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.3, -1.0).normalized();
  const auto t = caster.firstHit(origin, direction, 2.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, (0.3 - 0.02) / -direction.z(), kExact);
}

TEST(HeightfieldRaycaster, FirstHitOnTiltedPlaneMatchesClosedForm) {
  // z = a·x + b·y + c is reproduced exactly by bilinear interpolation, so the
  // crossing must agree with the ray–plane intersection.
  const double a = 0.3, b = -0.2, c = 0.01;
  const HeightGrid terrain = test::planeTerrain(120, 120, 0.005, a, b, c);
  const HeightfieldRaycaster caster(terrain);
  const Eigen::Vector3d origin(0.05, 0.3, 0.4);
  const Eigen::Vector3d direction = Eigen::Vector3d(0.8, 0.1, -0.6).normalized();
  const double expected = (a * origin.x() + b * origin.y() + c - origin.z()) /
                          (direction.z() - a * direction.x() - b * direction.y());
  const auto t = caster.firstHit(origin, direction, 2.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, expected, 1e-10);
}

TEST(HeightfieldRaycaster, RayAwayFromTheSurfaceOrTooShortMisses) {
  const HeightGrid terrain = test::planeTerrain(50, 50, 0.005, 0.0, 0.0, 0.0);
  const HeightfieldRaycaster caster(terrain);
  const Eigen::Vector3d origin(0.1, 0.1, 0.1);
  EXPECT_FALSE(caster.firstHit(origin, Eigen::Vector3d::UnitZ(), 1.0).has_value());
  EXPECT_FALSE(caster.firstHit(origin, Eigen::Vector3d::UnitX(), 1.0).has_value());
  const Eigen::Vector3d down_forward = Eigen::Vector3d(1.0, 0.0, -1.0).normalized();
  // The crossing is 0.1·√2 ≈ 0.141 m away.
  EXPECT_FALSE(caster.firstHit(origin, down_forward, 0.14).has_value());
  EXPECT_TRUE(caster.firstHit(origin, down_forward, 0.15).has_value());
  // Leaving the grid before reaching the surface.
  EXPECT_FALSE(caster.firstHit({0.2, 0.1, 0.5}, down_forward, 2.0).has_value());
}

TEST(HeightfieldRaycaster, VerticalRayHitsTheCellBelow) {
  HeightGrid terrain = test::planeTerrain(40, 40, 0.005, 0.0, 0.0, 0.0);
  test::addBox(terrain, 0.0475, 0.0725, 0.0475, 0.0725, 0.03);
  const HeightfieldRaycaster caster(terrain);
  const auto t = caster.firstHit({0.06, 0.06, 0.2}, -Eigen::Vector3d::UnitZ(), 1.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 0.2 - 0.03, kExact);
}

TEST(HeightfieldRaycaster, HorizontalRayStopsAtTheBoxFace) {
  HeightGrid terrain = test::planeTerrain(40, 80, 0.005, 0.0, 0.0, 0.0);
  test::addBox(terrain, 0.2475, 0.3025, 0.0, 0.2, 0.05);  // face: last ground cell 0.245, box 0.25
  const HeightfieldRaycaster caster(terrain);
  const auto t = caster.firstHit({0.0, 0.1, 0.02}, Eigen::Vector3d::UnitX(), 1.0);
  ASSERT_TRUE(t.has_value());
  // The bilinear surface ramps from 0 at x = 0.245 to 0.05 at x = 0.25.
  EXPECT_NEAR(*t, 0.245 + 0.005 * 0.02 / 0.05, 1e-9);
}

TEST(HeightfieldRaycaster, LineOfSightIsBlockedOnlyByTerrainInBetween) {
  HeightGrid terrain = test::planeTerrain(40, 80, 0.005, 0.0, 0.0, 0.0);
  test::addBox(terrain, 0.1975, 0.2225, 0.0, 0.2, 0.04);
  const HeightfieldRaycaster caster(terrain);
  const Eigen::Vector3d camera(0.05, 0.1, 0.05);
  // Over the box: height of the sight line at x = 0.2 is 0.05·(1 − 0.15/0.3) = 0.025 < 0.04.
  EXPECT_FALSE(caster.lineOfSight(camera, {0.35, 0.1, 0.0}, 0.0025, 1e-4));
  // In front of the box the ground is in plain view.
  EXPECT_TRUE(caster.lineOfSight(camera, {0.15, 0.1, 0.0}, 0.0025, 1e-4));
  // From high above the box does not block.
  EXPECT_TRUE(caster.lineOfSight({0.05, 0.1, 0.5}, {0.35, 0.1, 0.0}, 0.0025, 1e-4));
}

TEST(HeightfieldRaycaster, UnknownCellsAreNoSurface) {
  HeightGrid terrain = test::planeTerrain(40, 40, 0.005, 0.0, 0.0, 0.0);
  for (int i = 0; i < 40; ++i) {
    for (int j = 10; j < 20; ++j)
      terrain(i, j) = std::numeric_limits<double>::quiet_NaN();
  }
  const HeightfieldRaycaster caster(terrain);
  // A sight line 1 cm below ground level is blocked over known ground but
  // not over the unknown band.
  EXPECT_FALSE(caster.lineOfSight({0.12, 0.1, -0.01}, {0.155, 0.1, -0.01}, 0.0025, 1e-4));
  EXPECT_TRUE(caster.lineOfSight({0.055, 0.1, -0.01}, {0.09, 0.1, -0.01}, 0.0025, 1e-4));
  // A ray that would hit inside the band passes over it and meets the known
  // ground beyond already below the surface: no visible hit.
  const Eigen::Vector3d direction = Eigen::Vector3d(1.0, 0.0, -1.0).normalized();
  EXPECT_FALSE(caster.firstHit({0.0, 0.1, 0.07}, direction, 1.0).has_value());
}

TEST(HeightfieldRaycaster, RejectsTerrainWithoutKnownHeights) {
  GridGeometry g;
  g.rows = 4;
  g.cols = 4;
  const HeightGrid unknown(g, std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(HeightfieldRaycaster{unknown}, InputError);
  EXPECT_THROW(HeightfieldRaycaster{HeightGrid{}}, InputError);
}

}  // namespace
}  // namespace foothold
