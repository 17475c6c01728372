#include "foothold/selection/baseline_planners.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "foothold/core/error.hpp"
#include "selection/selection_fixtures.hpp"

namespace foothold {
namespace {

using testing::kResolution;
using testing::stepMap;

constexpr int kEdgeCol = 30;
const Eigen::Vector2d kOnTheEdge(kEdgeCol* kResolution, 30 * kResolution);
const Eigen::Vector2d kCentre(0.15, 0.15);

int countReason(const SelectionWorkspace& ws, ExclusionReason reason) {
  return static_cast<int>(std::count(ws.exclusion.begin(), ws.exclusion.end(), reason));
}

// A plane rising along x with the given slope [rad].
HeightGrid rampMap(double slope) {
  HeightGrid map(testing::testGeometry(), 0.0);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c)
      map(r, c) = std::tan(slope) * c * kResolution;
  }
  return map;
}

TEST(NominalPlanner, AlwaysTakesTheNominalCell) {
  const HeightGrid map = stepMap(kEdgeCol, 0.03);
  NominalPlanner planner;
  SelectionWorkspace ws;
  const FootholdChoice choice = planner.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  EXPECT_EQ(choice.cell, (CellIndex{30, kEdgeCol}));
  EXPECT_EQ(choice.acceptable_cells, 1);
  EXPECT_EQ(countReason(ws, ExclusionReason::kNotNominal), 224);
  EXPECT_FALSE(planner.choose({.map = map, .nominal_xy = {-1.0, 0.1}}, ws).found);
  EXPECT_THROW(NominalPlanner(4), InputError);
}

TEST(RandomPlanner, IsDeterministicForASeed) {
  const HeightGrid map = stepMap(kEdgeCol, 0.03);
  RandomPlanner a({}, 42);
  RandomPlanner b({}, 42);
  RandomPlanner c({}, 43);
  SelectionWorkspace ws;
  bool any_difference = false;
  for (int step = 0; step < 30; ++step) {
    const CellIndex ca = a.choose({.map = map, .nominal_xy = kCentre}, ws).cell;
    const CellIndex cb = b.choose({.map = map, .nominal_xy = kCentre}, ws).cell;
    const CellIndex cc = c.choose({.map = map, .nominal_xy = kCentre}, ws).cell;
    EXPECT_EQ(ca, cb);
    any_difference = any_difference || !(ca == cc);
  }
  EXPECT_TRUE(any_difference) << "another seed gives another sequence";
}

TEST(RandomPlanner, PicksOnlyAcceptableCellsAndReachesAllOfThem) {
  HeightGrid map = stepMap(kEdgeCol, 0.03);
  // Unknown heights on rows below 28; reachable only left of x = 0.16.
  for (int r = 0; r < 28; ++r) {
    for (int c = 0; c < map.cols(); ++c)
      map(r, c) = std::nan("");
  }
  const ReachabilityPredicate left = [](const Eigen::Vector3d& foot) { return foot.x() < 0.16; };
  RandomPlanner planner({}, 7);
  SelectionWorkspace ws;
  std::set<std::pair<int, int>> seen;
  int acceptable = 0;
  for (int draw = 0; draw < 3000; ++draw) {
    const FootholdChoice choice =
        planner.choose({.map = map, .nominal_xy = kCentre, .reachable = &left}, ws);
    ASSERT_TRUE(choice.found);
    EXPECT_FALSE(std::isnan(map(choice.cell)));
    EXPECT_LT(choice.position.x(), 0.16);
    EXPECT_EQ(ws.exclusion[static_cast<std::size_t>(choice.window_index)], ExclusionReason::kNone);
    seen.insert({choice.cell.row, choice.cell.col});
    acceptable = choice.acceptable_cells;
  }
  // Window rows 23..37 with rows 28..37 known (10), columns 23..31 reachable (9).
  EXPECT_EQ(acceptable, 10 * 9);
  EXPECT_EQ(static_cast<int>(seen.size()), acceptable) << "uniform: every cell comes up";
  const ReachabilityPredicate nothing = [](const Eigen::Vector3d&) { return false; };
  EXPECT_FALSE(
      planner.choose({.map = map, .nominal_xy = kCentre, .reachable = &nothing}, ws).found);
}

TEST(HeuristicPlanner, RejectsTheEdgeAndTakesTheNearestSafeCell) {
  const HeuristicParams params;
  const HeightGrid map = stepMap(kEdgeCol, 0.03);
  HeuristicPlanner planner(params);
  SelectionWorkspace ws;
  const FootholdChoice choice = planner.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  const int margin = static_cast<int>(params.edge_radius / kResolution);  // 3 cells
  ASSERT_EQ(margin, 3);
  // Along the nominal row: the two cells whose 3 x 3 plane spans the step are
  // steep; then, within the edge radius, top-edge cells above and cliff-base
  // cells below.
  for (int c = 0; c < 15; ++c) {
    const int col = ws.features.first.col + c;
    ExclusionReason expected = ExclusionReason::kNone;
    if (col == kEdgeCol - 1 || col == kEdgeCol) {
      expected = ExclusionReason::kSteepSlope;
    } else if (col > kEdgeCol && col < kEdgeCol + margin) {
      expected = ExclusionReason::kNearTopEdge;
    } else if (col < kEdgeCol - 1 && col >= kEdgeCol - margin) {
      expected = ExclusionReason::kNearCliffBase;
    }
    EXPECT_EQ(ws.exclusion[static_cast<std::size_t>(7 * 15 + c)], expected) << "column " << col;
  }
  EXPECT_EQ(choice.cell.row, 30);
  EXPECT_EQ(choice.cell.col, kEdgeCol + margin) << "nearest cell beyond the edge radius";
  EXPECT_NEAR(choice.q, margin * kResolution, 1e-12);
  EXPECT_EQ(countReason(ws, ExclusionReason::kNearCliffBase), 2 * 15);
}

TEST(HeuristicPlanner, TakesTheNominalCellOnFlatGroundAndGentleSlopes) {
  HeuristicPlanner planner;
  SelectionWorkspace ws;
  for (const double slope : {0.0, 0.15}) {
    const HeightGrid map = rampMap(slope);
    const FootholdChoice choice = planner.choose({.map = map, .nominal_xy = kCentre}, ws);
    ASSERT_TRUE(choice.found) << slope;
    EXPECT_EQ(choice.cell, (CellIndex{30, 30})) << slope;
    EXPECT_EQ(choice.acceptable_cells, 225) << slope;
  }
}

TEST(HeuristicPlanner, RejectsSteepSlopes) {
  HeuristicPlanner planner;
  SelectionWorkspace ws;
  const HeightGrid map = rampMap(0.5);  // 29°, above the 20° default
  EXPECT_FALSE(planner.choose({.map = map, .nominal_xy = kCentre}, ws).found);
  EXPECT_EQ(countReason(ws, ExclusionReason::kSteepSlope), 225);
}

TEST(HeuristicPlanner, RejectsHoles) {
  // A pit of radius 2 cm and depth 2 cm around the nominal foothold.
  HeightGrid map(testing::testGeometry(), 0.0);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      if ((cellCentre(map.geometry(), {r, c}) - kCentre).norm() < 0.02) map(r, c) = -0.02;
    }
  }
  HeuristicPlanner planner;
  SelectionWorkspace ws;
  const FootholdChoice choice = planner.choose({.map = map, .nominal_xy = kCentre}, ws);
  EXPECT_EQ(ws.exclusion[7 * 15 + 7], ExclusionReason::kHole);
  ASSERT_TRUE(choice.found);
  EXPECT_EQ(map(choice.cell), 0.0) << "chosen outside the pit";
  EXPECT_GT(countReason(ws, ExclusionReason::kHole), 9);
}

// The heuristic judges the map itself: coefficient heights meant for the
// decision surface (here a flat grid that hides the pit) change nothing.
TEST(HeuristicPlanner, IgnoresTheCoefficientHeights) {
  HeightGrid map(testing::testGeometry(), 0.0);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      if ((cellCentre(map.geometry(), {r, c}) - kCentre).norm() < 0.02) map(r, c) = -0.02;
    }
  }
  const HeightGrid flat(map.geometry(), 0.0);
  HeuristicPlanner planner;
  SelectionWorkspace plain;
  SelectionWorkspace with_coefficients;
  const FootholdChoice a = planner.choose({.map = map, .nominal_xy = kCentre}, plain);
  const FootholdChoice b = planner.choose(
      {.map = map, .nominal_xy = kCentre, .coefficient_map = &flat}, with_coefficients);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_EQ(a.cell.row, b.cell.row);
  EXPECT_EQ(a.cell.col, b.cell.col);
  EXPECT_EQ(plain.exclusion, with_coefficients.exclusion);
}

TEST(HeuristicPlanner, RejectsBadParameters) {
  HeuristicParams p;
  p.max_slope = 0.0;
  EXPECT_THROW(HeuristicPlanner{p}, InputError);
  p = {};
  p.edge_height = -0.01;
  EXPECT_THROW(HeuristicPlanner{p}, InputError);
  p = {};
  p.window = 0;
  EXPECT_THROW(HeuristicPlanner{p}, InputError);
}

}  // namespace
}  // namespace foothold
