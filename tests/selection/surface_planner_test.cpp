#include "foothold/selection/surface_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"
#include "selection/selection_fixtures.hpp"

namespace foothold {
namespace {

using testing::bowlMap;
using testing::k2PenaltySurface;
using testing::kResolution;
using testing::stepMap;

constexpr int kEdgeCol = 30;
constexpr double kStepHeight = 0.015;
const Eigen::Vector2d kOnTheEdge(kEdgeCol* kResolution, 30 * kResolution);

int countReason(const SelectionWorkspace& ws, ExclusionReason reason) {
  return static_cast<int>(std::count(ws.exclusion.begin(), ws.exclusion.end(), reason));
}

TEST(SurfacePlanner, AvoidsTheStepEdgeForTheNearestFlatCell) {
  const HeightGrid map = stepMap(kEdgeCol, kStepHeight);
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  const Eigen::Vector3d down(0, 0, -1);
  EXPECT_EQ(coefficientK2(map, choice.cell), 0.0) << "chosen cell must be flat";
  // Brute force: the flat window cell nearest to the nominal foothold.
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ws.q.size(); ++i) {
    const CellIndex c = ws.features.mapCell(static_cast<int>(i) / 15, static_cast<int>(i) % 15);
    if (map.geometry().contains(c) && coefficientK2(map, c) == 0.0) {
      nearest = std::min(nearest, coefficientK4(map.geometry(), c, kOnTheEdge));
    }
  }
  EXPECT_DOUBLE_EQ(ws.features.k4[static_cast<std::size_t>(choice.window_index)], nearest);
  EXPECT_NE(choice.cell.col, kEdgeCol - 1);
  EXPECT_NE(choice.cell.col, kEdgeCol);
  EXPECT_EQ(choice.acceptable_cells, 225);
  // The chosen Q is the formula's.
  const TerrainCoefficients k = computeCoefficients(map, choice.cell, down, kOnTheEdge);
  EXPECT_DOUBLE_EQ(choice.q, selector.surface().evaluate(k) + 8.0 * k.k4);
  EXPECT_DOUBLE_EQ(choice.position.z(), kStepHeight);
}

TEST(SurfacePlanner, QIsPredictedSlipPlusKTimesK4InEveryCell) {
  const HeightGrid map = stepMap(kEdgeCol, kStepHeight);
  LearnedPlannerParams params;
  params.k = 3.5;
  SurfacePlanner selector(k2PenaltySurface(), params);
  SelectionWorkspace ws;
  (void)selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  for (std::size_t i = 0; i < ws.q.size(); ++i) {
    const TerrainCoefficients k{ws.features.k1[i], ws.features.k2[i], ws.features.k3[i],
                                ws.features.k4[i]};
    EXPECT_DOUBLE_EQ(ws.q[i], selector.surface().evaluate(k) + 3.5 * k.k4);
  }
}

TEST(SurfacePlanner, LargerKPullsTheChoiceTowardTheNominalFoothold) {
  const Eigen::Vector2d apex(0.15, 0.15);
  const Eigen::Vector2d nominal(0.15 + 6 * kResolution, 0.15 - 5 * kResolution);
  const HeightGrid map = bowlMap(apex, 2.0);
  SelectionWorkspace ws;
  double previous = std::numeric_limits<double>::infinity();
  for (const double k : {0.0, 0.05, 0.2, 1.0, 5.0, 1000.0}) {
    LearnedPlannerParams params;
    params.k = k;
    SurfacePlanner selector(k2PenaltySurface(), params);
    const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = nominal}, ws);
    ASSERT_TRUE(choice.found) << k;
    const double distance = ws.features.k4[static_cast<std::size_t>(choice.window_index)];
    EXPECT_LE(distance, previous) << "k = " << k;
    previous = distance;
    if (k == 0.0) {
      EXPECT_NEAR((choice.position.head<2>() - apex).norm(), 0.0, 1e-12) << "the bowl's bottom";
    }
  }
  EXPECT_NEAR(previous, 0.0, 1e-12) << "a large k picks the nominal cell";
}

TEST(SurfacePlanner, AllUnknownWindowHasNoAcceptableCell) {
  HeightGrid map(testing::testGeometry(), std::numeric_limits<double>::quiet_NaN());
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  EXPECT_FALSE(choice.found);
  EXPECT_EQ(choice.acceptable_cells, 0);
  EXPECT_EQ(countReason(ws, ExclusionReason::kUnknown), 225);
  // A nominal foothold far off the map is no exception either.
  const HeightGrid flat = stepMap(kEdgeCol, 0.0);
  EXPECT_FALSE(selector.choose({.map = flat, .nominal_xy = {5.0, 5.0}}, ws).found);
}

TEST(SurfacePlanner, HonoursTheReachabilityPredicate) {
  const HeightGrid map = stepMap(kEdgeCol, kStepHeight);
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  double worst_z_error = 0.0;
  int calls = 0;
  // Only cells left of the edge (the low side) are reachable.
  const ReachabilityPredicate left = [&](const Eigen::Vector3d& foot) {
    ++calls;
    const CellIndex c = *cellContaining(map.geometry(), foot.head<2>());
    worst_z_error = std::max(worst_z_error, std::abs(foot.z() - map(c)));
    return foot.x() < kOnTheEdge.x() - 0.5 * kResolution;
  };
  const FootholdChoice choice =
      selector.choose({.map = map, .nominal_xy = kOnTheEdge, .reachable = &left}, ws);
  ASSERT_TRUE(choice.found);
  EXPECT_LT(choice.cell.col, kEdgeCol);
  EXPECT_EQ(coefficientK2(map, choice.cell), 0.0);
  EXPECT_EQ(choice.cell.col, kEdgeCol - 2) << "the nearest flat cell on the low side";
  EXPECT_EQ(worst_z_error, 0.0) << "the predicate gets the cell's height";
  EXPECT_EQ(countReason(ws, ExclusionReason::kUnreachable), 15 * 8);
  EXPECT_EQ(calls, 225);
  const ReachabilityPredicate nothing = [](const Eigen::Vector3d&) { return false; };
  EXPECT_FALSE(
      selector.choose({.map = map, .nominal_xy = kOnTheEdge, .reachable = &nothing}, ws).found);
}

TEST(SurfacePlanner, ExcludesCellsOutsideTheTrainingBounds) {
  // A 5 cm step gives |K1| = 0.15 m next to it, beyond the surface's 0.05.
  const HeightGrid map = stepMap(kEdgeCol, 0.05);
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(choice.found);
  EXPECT_EQ(countReason(ws, ExclusionReason::kOutsideTrainingBounds), 2 * 15);
  for (int r = 0; r < 15; ++r) {
    for (const int col : {kEdgeCol - 1, kEdgeCol}) {
      const int c = col - ws.features.first.col;
      EXPECT_EQ(ws.exclusion[static_cast<std::size_t>(r * 15 + c)],
                ExclusionReason::kOutsideTrainingBounds);
      EXPECT_TRUE(std::isfinite(ws.q[static_cast<std::size_t>(r * 15 + c)])) << "Q still shown";
    }
  }
}

TEST(SurfacePlanner, QThresholdCanLeaveNothingAcceptable) {
  const HeightGrid map = stepMap(kEdgeCol, kStepHeight);
  LearnedPlannerParams params;
  params.q_max = 0.08;  // the flat nominal-distance cells have Q >= 0.05 + 8 · 0.005 = 0.09
  SurfacePlanner selector(k2PenaltySurface(), params);
  SelectionWorkspace ws;
  const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  EXPECT_FALSE(choice.found);
  EXPECT_EQ(countReason(ws, ExclusionReason::kQAboveMax), 225);
  params.q_max = 0.0901;
  SurfacePlanner looser(k2PenaltySurface(), params);
  const FootholdChoice one = looser.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  ASSERT_TRUE(one.found);
  EXPECT_EQ(one.acceptable_cells, 1);
  EXPECT_LE(one.q, 0.0901);
}

TEST(SurfacePlanner, CertaintyAndInferredCellsAreExcludedByDefault) {
  const HeightGrid map = stepMap(kEdgeCol, 0.0);  // flat
  CertaintyGrid certainty(map.geometry(), 5);
  Grid<std::uint8_t> inferred(map.geometry(), 0);
  const CellIndex nominal_cell = *cellContaining(map.geometry(), kOnTheEdge);
  certainty(nominal_cell) = 1;
  inferred(nominal_cell.row, nominal_cell.col + 1) = 1;
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  const FootholdQuery query{
      .map = map, .nominal_xy = kOnTheEdge, .certainty = &certainty, .inferred = &inferred};
  const FootholdChoice choice = selector.choose(query, ws);
  ASSERT_TRUE(choice.found);
  EXPECT_NE(choice.cell, nominal_cell);
  EXPECT_EQ(countReason(ws, ExclusionReason::kLowCertainty), 1);
  EXPECT_EQ(countReason(ws, ExclusionReason::kInferred), 1);
  EXPECT_EQ(ws.exclusion[7 * 15 + 7], ExclusionReason::kLowCertainty);
  EXPECT_EQ(ws.exclusion[7 * 15 + 8], ExclusionReason::kInferred);

  LearnedPlannerParams off;
  off.certainty.enabled = false;
  SurfacePlanner ignoring(k2PenaltySurface(), off);
  EXPECT_EQ(ignoring.choose(query, ws).cell, nominal_cell);

  GridGeometry other = testing::testGeometry();
  other.rows = 10;
  CertaintyGrid small(other, 5);
  EXPECT_THROW(
      (void)selector.choose({.map = map, .nominal_xy = kOnTheEdge, .certainty = &small}, ws),
      InputError);
}

TEST(SurfacePlanner, ReusesTheWorkspaceWithoutReallocating) {
  const HeightGrid map = stepMap(kEdgeCol, kStepHeight);
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  const FootholdChoice first = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  const double* q_data = ws.q.data();
  const double* k3_data = ws.features.k3.data();
  const auto* reasons = ws.exclusion.data();
  for (int step = 0; step < 5; ++step) {
    const Eigen::Vector2d nominal = kOnTheEdge + Eigen::Vector2d(0.002 * step, 0.001 * step);
    (void)selector.choose({.map = map, .nominal_xy = nominal}, ws);
  }
  const FootholdChoice again = selector.choose({.map = map, .nominal_xy = kOnTheEdge}, ws);
  EXPECT_EQ(ws.q.data(), q_data);
  EXPECT_EQ(ws.features.k3.data(), k3_data);
  EXPECT_EQ(ws.exclusion.data(), reasons);
  EXPECT_EQ(again.cell, first.cell);
  EXPECT_EQ(again.q, first.q);
}

TEST(SurfacePlanner, RejectsBadParametersAndQueries) {
  LearnedPlannerParams even;
  even.window = 14;
  EXPECT_THROW(SurfacePlanner(k2PenaltySurface(), even), InputError);
  LearnedPlannerParams negative;
  negative.k = -1.0;
  EXPECT_THROW(SurfacePlanner(k2PenaltySurface(), negative), InputError);
  EXPECT_THROW(SurfacePlanner(nullptr), InputError);
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  const HeightGrid map = stepMap(kEdgeCol, kStepHeight);
  EXPECT_THROW((void)selector.choose({.map = map, .nominal_xy = {std::nan(""), 0.0}}, ws),
               InputError);
  EXPECT_THROW((void)selector.choose(
                   {.map = map, .nominal_xy = kOnTheEdge, .foot_direction = {0, 0, 0}}, ws),
               InputError);
}

// With coefficient heights in the query, K1..K4 come from them and the
// foothold's height from the map: on a step map whose coefficient heights
// are flat, every cell scores alike and the nominal cell wins.
TEST(SurfacePlanner, ReadsItsCoefficientsFromTheCoefficientHeights) {
  const HeightGrid map = stepMap(kEdgeCol, kStepHeight);
  const HeightGrid flat(map.geometry(), 0.0);
  SurfacePlanner selector(k2PenaltySurface());
  SelectionWorkspace ws;
  const FootholdChoice choice =
      selector.choose({.map = map, .nominal_xy = kOnTheEdge, .coefficient_map = &flat}, ws);
  ASSERT_TRUE(choice.found);
  for (std::size_t i = 0; i < ws.q.size(); ++i) {
    ASSERT_EQ(ws.features.k2[i], 0.0);
    const CellIndex c = ws.features.mapCell(static_cast<int>(i) / 15, static_cast<int>(i) % 15);
    ASSERT_EQ(ws.features.z[i], map(c)) << "the window's heights are the map's";
  }
  EXPECT_EQ(ws.features.k4[static_cast<std::size_t>(choice.window_index)], 0.0);
  EXPECT_EQ(choice.position.z(), map(choice.cell));

  const HeightGrid other(GridGeometry{.rows = 10, .cols = 10, .resolution = kResolution}, 0.0);
  EXPECT_THROW(
      (void)selector.choose({.map = map, .nominal_xy = kOnTheEdge, .coefficient_map = &other}, ws),
      InputError);
}

}  // namespace
}  // namespace foothold
