#include "foothold/terrain/bumpy_slope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

TEST(BumpySlope, APlainSlopeFallsAlongItsDownhillDirectionFromTheAnchor) {
  const GridGeometry g = terrainGeometry({0.5, 0.4});
  BumpySlopeParams params;
  params.inclination = 10.0 * std::numbers::pi / 180.0;
  params.downhill_direction = std::numbers::pi / 2;  // falls towards +y
  params.anchor = {0.2, 0.1};
  params.bumps.reset();
  const HeightGrid grid = generateBumpySlope(g, params, 1);
  const double gradient = std::tan(params.inclination);
  for (int i = 0; i < g.rows; i += 5) {
    for (int j = 0; j < g.cols; j += 5) {
      const Eigen::Vector2d p = cellCentre(g, {i, j});
      ASSERT_NEAR(grid(i, j), -gradient * (p.y() - 0.1), 1e-12);
    }
  }
}

TEST(BumpySlope, BumpsAreCentredOnThePlane) {
  const GridGeometry g = terrainGeometry({0.5, 0.4});
  BumpySlopeParams params;
  params.inclination = 0.0;
  params.bumps = RoughTerrainParams{.amplitude = 0.01};
  const HeightGrid grid = generateBumpySlope(g, params, 7);
  const auto [low, high] = std::minmax_element(grid.values().begin(), grid.values().end());
  EXPECT_NEAR(*low, -0.005, 1e-12);
  EXPECT_NEAR(*high, 0.005, 1e-12);
}

TEST(BumpySlope, BadParametersAreInputErrors) {
  const GridGeometry g = terrainGeometry({0.2, 0.2});
  const auto fails = [&](auto change) {
    BumpySlopeParams params;
    change(params);
    EXPECT_THROW((void)generateBumpySlope(g, params, 1), InputError);
  };
  fails([](BumpySlopeParams& p) { p.inclination = -0.1; });
  fails([](BumpySlopeParams& p) { p.inclination = 1.3; });
  fails([](BumpySlopeParams& p) { p.downhill_direction = INFINITY; });
  fails([](BumpySlopeParams& p) { p.anchor.x() = std::nan(""); });
  fails([](BumpySlopeParams& p) { p.bumps->amplitude = 0.0; });
}

}  // namespace
}  // namespace foothold
