#include "foothold/selection/score_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "foothold/core/csv_table.hpp"
#include "foothold/selection/surface_planner.hpp"
#include "learning/test_support.hpp"
#include "selection/selection_fixtures.hpp"

namespace foothold {
namespace {

TEST(ScoreTable, HoldsEveryWindowCellWithItsAssessment) {
  const HeightGrid map = testing::stepMap(30, 0.015);
  SurfacePlanner selector(testing::k2PenaltySurface());
  SelectionWorkspace ws;
  // Near the map's corner, so that part of the window lies off the map.
  const Eigen::Vector2d nominal(0.01, 0.02);
  const FootholdChoice choice = selector.choose({.map = map, .nominal_xy = nominal}, ws);
  ASSERT_TRUE(choice.found);
  testing::ScratchDirectory dir;
  writeScoreTable(dir / "scores.csv", map.geometry(), ws, choice);

  const CsvTable t = readCsvTable(dir / "scores.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"i", "j", "x", "y", "K1", "K2", "K3", "K4", "Q",
                                                "excluded", "z", "chosen"}));
  ASSERT_EQ(t.rows.size(), 225u);
  int chosen_rows = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const CellIndex cell = ws.features.mapCell(static_cast<int>(r) / 15, static_cast<int>(r) % 15);
    EXPECT_EQ(t.number(r, 0), cell.row);
    EXPECT_EQ(t.number(r, 1), cell.col);
    EXPECT_EQ(t.number(r, 2), cellCentre(map.geometry(), cell).x());
    EXPECT_EQ(t.number(r, 3), cellCentre(map.geometry(), cell).y());
    const double q = t.number(r, 8);
    if (std::isnan(ws.q[r])) {
      EXPECT_TRUE(std::isnan(q));
    } else {
      EXPECT_EQ(q, ws.q[r]);
    }
    EXPECT_EQ(t.rows[r][9], exclusionName(ws.exclusion[r]));
    if (t.rows[r][11] == "1") {
      ++chosen_rows;
      EXPECT_EQ(static_cast<int>(r), choice.window_index);
      EXPECT_EQ(t.rows[r][9], "none");
    }
  }
  EXPECT_EQ(chosen_rows, 1);
  // Row 0 of the window is off the map: unknown, NaN coefficients.
  EXPECT_LT(t.number(0, 0), 0);
  EXPECT_EQ(t.rows[0][9], "unknown");
  EXPECT_TRUE(std::isnan(t.number(0, 4)));
}

TEST(ExclusionReason, EveryReasonHasItsOwnName) {
  std::set<std::string_view> names;
  for (int r = 0; r <= static_cast<int>(ExclusionReason::kNotNominal); ++r) {
    const std::string_view name = exclusionName(static_cast<ExclusionReason>(r));
    EXPECT_NE(name, "unknown_reason");
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  EXPECT_EQ(exclusionName(ExclusionReason::kNone), "none");
  EXPECT_EQ(exclusionName(ExclusionReason::kOutsideTrainingBounds), "outside_training_bounds");
}

}  // namespace
}  // namespace foothold
