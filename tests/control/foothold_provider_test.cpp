// The controller's foothold boundary: the grid nominal provider and the
// adapter from the selection module's planners.
#include "foothold/control/foothold_provider.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "foothold/control/planner_foothold_provider.hpp"
#include "foothold/control/trunk_pose.hpp"
#include "foothold/core/error.hpp"
#include "foothold/selection/baseline_planners.hpp"

namespace foothold {
namespace {

HeightGrid plane(double z0, double slope_x = 0.0) {
  GridGeometry g;
  g.rows = 121;
  g.cols = 121;
  g.resolution = 0.005;
  HeightGrid grid(g);
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j)
      grid(i, j) = z0 + slope_x * j * g.resolution;
  }
  return grid;
}

// A request for the left middle leg of a robot standing at (0.3, 0.3),
// trunk at the nominal height over ground at z0.
FootholdRequest request(const HexapodModel& model, double z0) {
  FootholdRequest r;
  r.leg = kLegLM;
  const Eigen::Vector3d trunk(0.3, 0.3, z0 + model.trunkOriginHeight(0.04));
  r.trunk_at_touchdown = poseFromRollPitchYaw(trunk, 0, 0, 0);
  r.trunk_at_lift_off = r.trunk_at_touchdown;
  r.nominal_xy = trunk.head<2>() + model.stance().feet[kLegLM] + Eigen::Vector2d(0.001, 0.0012);
  return r;
}

TEST(GridNominalProviderTest, ChoosesTheNominalCellWithItsCoefficients) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.01);
  GridNominalProvider provider(model, grid);
  const FootholdRequest r = request(model, 0.01);
  const ProvidedFoothold answer = provider.choose(r);
  ASSERT_TRUE(answer.found);
  const auto cell = cellContaining(grid.geometry(), r.nominal_xy);
  ASSERT_TRUE(cell.has_value());
  const Eigen::Vector2d centre = cellCentre(grid.geometry(), *cell);
  EXPECT_DOUBLE_EQ(answer.position.x(), centre.x());
  EXPECT_DOUBLE_EQ(answer.position.y(), centre.y());
  EXPECT_DOUBLE_EQ(answer.position.z(), 0.01);
  EXPECT_NEAR(answer.coefficients.k1, 0.0, 1e-15);
  EXPECT_NEAR(answer.coefficients.k2, 0.0, 1e-15);
  EXPECT_NEAR(answer.coefficients.k3, std::numbers::pi, 1e-12);  // flat, f straight down
  EXPECT_NEAR(answer.coefficients.k4, (centre - r.nominal_xy).norm(), 1e-15);
  EXPECT_TRUE(std::isnan(answer.q));
  EXPECT_NEAR(provider.terrainHeight({0.2, 0.2}), 0.01, 1e-15);
}

TEST(GridNominalProviderTest, RefusesUnreachableUnknownAndOffMapFootholds) {
  const HexapodModel model;
  HeightGrid grid = plane(0.0);
  GridNominalProvider provider(model, grid);
  FootholdRequest r = request(model, 0.0);
  // The trunk far above the ground: the leg cannot reach down.
  r.trunk_at_lift_off.translation().z() += 0.2;
  EXPECT_FALSE(provider.choose(r).found);
  r = request(model, 0.0);
  const auto cell = cellContaining(grid.geometry(), r.nominal_xy);
  grid(*cell) = std::nan("");
  EXPECT_FALSE(provider.choose(r).found);
  r.nominal_xy = Eigen::Vector2d(5.0, 5.0);
  EXPECT_FALSE(provider.choose(r).found);
  EXPECT_TRUE(std::isnan(provider.terrainHeight({5.0, 5.0})));
}

TEST(PlannerFootholdProviderTest, NominalPlannerMatchesTheGridNominalProvider) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.0, 0.1);
  NominalPlanner planner;
  PlannerFootholdProvider adapter(model, planner, grid);
  GridNominalProvider reference(model, grid);
  FootholdRequest r = request(model, 0.0);
  r.touchdown_direction = Eigen::Vector3d(0.3, 0.1, -0.9).normalized();
  const ProvidedFoothold a = adapter.choose(r);
  const ProvidedFoothold b = reference.choose(r);
  ASSERT_TRUE(a.found);
  ASSERT_TRUE(b.found);
  EXPECT_EQ(adapter.name(), "nominal");
  EXPECT_DOUBLE_EQ(a.position.x(), b.position.x());
  EXPECT_DOUBLE_EQ(a.position.y(), b.position.y());
  EXPECT_DOUBLE_EQ(a.position.z(), b.position.z());
  EXPECT_DOUBLE_EQ(a.coefficients.k1, b.coefficients.k1);
  EXPECT_DOUBLE_EQ(a.coefficients.k2, b.coefficients.k2);
  EXPECT_DOUBLE_EQ(a.coefficients.k3, b.coefficients.k3);
  EXPECT_DOUBLE_EQ(a.coefficients.k4, b.coefficients.k4);
}

TEST(PlannerFootholdProviderTest, ReachabilityUsesBothTrunkPoses) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.0);
  RandomPlanner planner(RandomPlannerParams{}, 7);
  PlannerFootholdProvider adapter(model, planner, grid);
  FootholdRequest r = request(model, 0.0);
  const ProvidedFoothold ok = adapter.choose(r);
  ASSERT_TRUE(ok.found);
  EXPECT_TRUE(isFootholdReachableForRequest(model, r, ok.position));
  EXPECT_LE(std::abs(ok.position.x() - r.nominal_xy.x()), 0.0375 + 1e-9);
  EXPECT_LE(std::abs(ok.position.y() - r.nominal_xy.y()), 0.0375 + 1e-9);
  // At lift-off the trunk would be 0.3 m away: nothing in the window is reachable.
  r.trunk_at_lift_off.translation().x() += 0.3;
  EXPECT_FALSE(adapter.choose(r).found);
}

TEST(PlannerFootholdProviderTest, RejectsLayersOfAnotherGeometry) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.0);
  GridGeometry other = grid.geometry();
  other.rows = 10;
  const Grid<double> certainty(other, 5.0);
  NominalPlanner planner;
  EXPECT_THROW(PlannerFootholdProvider(model, planner, grid, &certainty), InputError);
}

}  // namespace
}  // namespace foothold
