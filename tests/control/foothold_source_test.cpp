// The controller's foothold boundary: the grid nominal source and the
// adapter from the selection module's planners.
#include "foothold/control/foothold_source.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "foothold/control/planner_foothold_source.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/trunk_pose.hpp"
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

TEST(GridNominalSourceTest, ChoosesTheNominalCellWithItsCoefficients) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.01);
  GridNominalSource source(model, grid);
  const FootholdRequest r = request(model, 0.01);
  const ProvidedFoothold answer = source.choose(r);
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
  EXPECT_NEAR(source.terrainHeight({0.2, 0.2}), 0.01, 1e-15);
}

TEST(GridNominalSourceTest, RefusesUnreachableUnknownAndOffMapFootholds) {
  const HexapodModel model;
  HeightGrid grid = plane(0.0);
  GridNominalSource source(model, grid);
  FootholdRequest r = request(model, 0.0);
  // The trunk far above the ground: the leg cannot reach down.
  r.trunk_at_lift_off.translation().z() += 0.2;
  EXPECT_FALSE(source.choose(r).found);
  r = request(model, 0.0);
  const auto cell = cellContaining(grid.geometry(), r.nominal_xy);
  grid(*cell) = std::nan("");
  EXPECT_FALSE(source.choose(r).found);
  r.nominal_xy = Eigen::Vector2d(5.0, 5.0);
  EXPECT_FALSE(source.choose(r).found);
  EXPECT_TRUE(std::isnan(source.terrainHeight({5.0, 5.0})));
}

TEST(PlannerFootholdSourceTest, NominalPlannerMatchesTheGridNominalSource) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.0, 0.1);
  NominalPlanner planner;
  PlannerFootholdSource adapter(model, planner, grid);
  GridNominalSource reference(model, grid);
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

TEST(PlannerFootholdSourceTest, ReachabilityUsesBothTrunkPoses) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.0);
  RandomPlanner planner(RandomPlannerParams{}, 7);
  PlannerFootholdSource adapter(model, planner, grid);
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

TEST(PlannerFootholdSourceTest, RejectsLayersOfAnotherGeometry) {
  const HexapodModel model;
  const HeightGrid grid = plane(0.0);
  GridGeometry other = grid.geometry();
  other.rows = 10;
  const CertaintyGrid certainty(other, 5);
  NominalPlanner planner;
  EXPECT_THROW(PlannerFootholdSource(model, planner, grid, &certainty), InputError);
}

// plane(0) (5 mm cells, cell (i, j) at (j, i) * 5 mm) with the cells
// `lower` names 5 cm down (gaps, edges).
HeightGrid gridWithDrops(const std::function<bool(int, int)>& lower) {
  HeightGrid grid = plane(0.0);
  for (int i = 0; i < grid.geometry().rows; ++i) {
    for (int j = 0; j < grid.geometry().cols; ++j) {
      if (lower(i, j)) grid(i, j) = -0.05;
    }
  }
  return grid;
}

TEST(FootSupportTest, AnEdgeCountsWithinTheEdgeRadiusOnly) {
  // Ground drops 5 cm from column 24 on: the edge cell centre is 4 cells
  // (2 cm) from the foothold's cell at column 20.
  const HeightGrid grid = gridWithDrops([](int, int j) { return j >= 24; });
  const Eigen::Vector3d foothold(20 * 0.005, 20 * 0.005, 0.0);
  EXPECT_TRUE(hasFootSupport(grid, foothold, 0.0195, 0.0, 0.015));
  EXPECT_FALSE(hasFootSupport(grid, foothold, 0.0200, 0.0, 0.015));
  // A wall radius does not see cells below the foothold.
  EXPECT_TRUE(hasFootSupport(grid, foothold, 0.0195, 0.05, 0.015));
  // A drop smaller than `drop` is support.
  EXPECT_TRUE(hasFootSupport(grid, foothold, 0.05, 0.05, 0.06));
  EXPECT_TRUE(hasFootSupport(grid, foothold, 0.0, 0.0, 0.015));  // both tests off
}

TEST(FootSupportTest, TheSidesOfAGapCountWithinTheWallRadius) {
  // A gap floor five cells (2.5 cm) wide, columns 18..22, between ground
  // 5 cm higher: its centre has the sides 1.5 cm away.
  const HeightGrid grid = gridWithDrops([](int, int j) { return j >= 18 && j <= 22; });
  const Eigen::Vector3d floor(20 * 0.005, 20 * 0.005, -0.05);
  // An edge disc the size of the foot finds no lower cell: the floor looks
  // like support...
  EXPECT_TRUE(hasFootSupport(grid, floor, 0.012, 0.012, 0.015));
  EXPECT_TRUE(hasFootSupport(grid, floor, 0.012, 0.0145, 0.015));
  // ...until the higher cells count within the full radius.
  EXPECT_FALSE(hasFootSupport(grid, floor, 0.012, 0.015, 0.015));
  EXPECT_FALSE(hasFootSupport(grid, floor, 0.012, 0.022, 0.015));
}

TEST(FootSupportTest, UnknownCellsAndTheMapBorderAreNotEvidence) {
  HeightGrid grid = gridWithDrops([](int, int) { return false; });
  grid(20, 22) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(hasFootSupport(grid, Eigen::Vector3d(0.1, 0.1, 0.0), 0.022, 0.022, 0.015));
  EXPECT_TRUE(hasFootSupport(grid, Eigen::Vector3d(0.0, 0.0, 0.0), 0.022, 0.022, 0.015));
  // A foothold off the map has nothing to test.
  EXPECT_TRUE(hasFootSupport(grid, Eigen::Vector3d(5.0, 5.0, 0.0), 0.022, 0.022, 0.015));
}

TEST(PlannerFootholdSourceTest, TheSupportTestRejectsAGapFloor) {
  const HexapodModel model;
  // Flat ground at 0 with a 2.5 cm wide, 2.5 cm deep trench along y through the
  // nominal foothold; the nominal planner takes the cell there.
  FootholdRequest r = request(model, 0.0);
  const double trench_x = r.nominal_xy.x();
  HeightGrid grid = plane(0.0);
  for (int i = 0; i < grid.geometry().rows; ++i) {
    for (int j = 0; j < grid.geometry().cols; ++j) {
      if (std::abs(j * grid.geometry().resolution - trench_x) < 0.0125) grid(i, j) = -0.025;
    }
  }
  // Random footholds in the window: how many land on the trench's floor.
  auto floorChoices = [&](double wall_radius) {
    RandomPlanner planner(RandomPlannerParams{}, 7);
    PlannerFootholdSource adapter(model, planner, grid);
    r.support_drop = 0.015;
    r.support_radius = 0.012;
    r.wall_radius = wall_radius;
    int on_floor = 0;
    for (int k = 0; k < 200; ++k) {
      const ProvidedFoothold answer = adapter.choose(r);
      EXPECT_TRUE(answer.found);
      if (answer.found && answer.position.z() < -0.01) ++on_floor;
    }
    return on_floor;
  };
  EXPECT_GT(floorChoices(0.012), 10);  // the edge disc alone accepts the floor
  EXPECT_EQ(floorChoices(0.022), 0);
}

}  // namespace
}  // namespace foothold
