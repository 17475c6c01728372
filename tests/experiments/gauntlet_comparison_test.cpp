// The paired comparison of planners on the benchmark, on made-up walks
// whose ratios are known.
#include "foothold/experiments/gauntlet_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

GauntletWalk walk(TerrainFamily family, const std::string& planner, int index, double slip) {
  GauntletWalk w;
  w.family = family;
  w.planner = planner;
  w.index = index;
  w.completed = true;
  w.mean_slip = slip;
  return w;
}

// Two families of `walks` scenes: the rule slips 0.1·(i + 1) on scene i, the
// model `ratio_rough` and `ratio_stairs` times as much.
GauntletResult madeUp(int walks, double ratio_rough, double ratio_stairs) {
  GauntletResult r;
  r.families = {TerrainFamily::kRough, TerrainFamily::kStairs};
  r.planners = {"heuristic", "learned"};
  r.walks = walks;
  for (TerrainFamily f : r.families) {
    const double ratio = f == TerrainFamily::kRough ? ratio_rough : ratio_stairs;
    for (int i = 0; i < walks; ++i)
      r.runs.push_back(walk(f, "heuristic", i, 0.1 * (i + 1)));
    for (int i = 0; i < walks; ++i)
      r.runs.push_back(walk(f, "learned", i, ratio * 0.1 * (i + 1)));
  }
  return r;
}

// A constant ratio on every scene is the ratio of every resample: the
// interval is that ratio exactly, and so is the mean's.
TEST(GauntletComparison, AConstantRatioHasAnIntervalOfThatRatio) {
  const GauntletComparisons c = compareGauntletPlanners(madeUp(10, 0.5, 1.25), "heuristic");
  EXPECT_EQ(c.reference, "heuristic");
  ASSERT_EQ(c.families.size(), 2U);
  EXPECT_EQ(c.families[0].family, TerrainFamily::kRough);
  EXPECT_EQ(c.families[0].planner, "learned");
  EXPECT_EQ(c.families[0].pairs, 10);
  EXPECT_EQ(c.families[0].lower, 10);
  EXPECT_NEAR(c.families[0].ratio, 0.5, 1e-12);
  EXPECT_NEAR(c.families[0].ratio_low, 0.5, 1e-12);
  EXPECT_NEAR(c.families[0].ratio_high, 0.5, 1e-12);
  EXPECT_EQ(c.families[1].lower, 0);
  EXPECT_NEAR(c.families[1].ratio, 1.25, 1e-12);
  EXPECT_NEAR(c.families[1].ratio_low, 1.25, 1e-12);
  ASSERT_EQ(c.means.size(), 1U);
  EXPECT_EQ(c.means[0].families, 2);
  EXPECT_NEAR(c.means[0].mean_ratio, 0.875, 1e-12);
  EXPECT_NEAR(c.means[0].low, 0.875, 1e-12);
  EXPECT_NEAR(c.means[0].high, 0.875, 1e-12);
}

// Scene-to-scene scatter widens the interval around the ratio of the means;
// the same options give the same interval, another seed another.
TEST(GauntletComparison, ScatterGivesAnIntervalAroundTheRatio) {
  GauntletResult r = madeUp(10, 1.0, 1.0);
  for (GauntletWalk& w : r.runs) {
    if (w.planner == "learned") w.mean_slip *= (w.index % 2 == 0 ? 0.6 : 1.3);
  }
  const GauntletComparisons c = compareGauntletPlanners(r, "heuristic");
  const GauntletComparison& rough = c.families[0];
  // Σ over scenes: 0.6·(0.1 + 0.3 + ... + 0.9) + 1.3·(0.2 + ... + 1.0), over 5.5.
  EXPECT_NEAR(rough.ratio, (0.6 * 2.5 + 1.3 * 3.0) / 5.5, 1e-12);
  EXPECT_EQ(rough.lower, 5);
  EXPECT_LT(rough.ratio_low, rough.ratio);
  EXPECT_GT(rough.ratio_high, rough.ratio);
  EXPECT_GE(rough.ratio_low, 0.6);
  EXPECT_LE(rough.ratio_high, 1.3);
  const GauntletComparisons again = compareGauntletPlanners(r, "heuristic");
  EXPECT_EQ(again.families[0].ratio_low, rough.ratio_low);
  EXPECT_EQ(again.means[0].high, c.means[0].high);
  const GauntletComparisons other = compareGauntletPlanners(r, "heuristic", {.seed = 2});
  EXPECT_NE(other.families[0].ratio_low, rough.ratio_low);
}

// Scenes where either walk measured no slip do not pair; a missing reference
// gives no comparison; bad options are refused.
TEST(GauntletComparison, PairsOnlyScenesBothWalked) {
  GauntletResult r = madeUp(4, 0.5, 0.5);
  r.runs[0].start_failed = true;       // rough, heuristic, scene 0
  r.runs[5].mean_slip = std::nan("");  // rough, learned, scene 1
  const GauntletComparisons c = compareGauntletPlanners(r, "heuristic");
  EXPECT_EQ(c.families[0].pairs, 2);
  EXPECT_NEAR(c.families[0].ratio, 0.5, 1e-12);
  EXPECT_EQ(c.families[1].pairs, 4);
  EXPECT_TRUE(compareGauntletPlanners(r, "nominal").means.empty());
  EXPECT_TRUE(gauntletComparisonMarkdown(compareGauntletPlanners(r, "nominal")).empty());
  EXPECT_THROW((void)compareGauntletPlanners(r, "heuristic", {.resamples = 10}), InputError);
}

TEST(GauntletComparison, WritesTheTableAndTheCsv) {
  const GauntletComparisons c = compareGauntletPlanners(madeUp(10, 0.5, 1.2), "heuristic");
  const std::string md = gauntletComparisonMarkdown(c);
  EXPECT_NE(md.find("## Against heuristic"), std::string::npos) << md;
  EXPECT_NE(md.find("| rough | learned | 10 | 10 | 0.50 | 0.50–0.50 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **mean over 2 families** | learned | | | **0.85** |"), std::string::npos)
      << md;
  const test_support::ScratchDirectory dir;
  writeGauntletComparisons(c, dir.path() / "comparison.csv");
  const CsvTable table = readCsvTable(dir.path() / "comparison.csv");
  ASSERT_EQ(table.rows.size(), 3U);
  EXPECT_EQ(table.header.front(), "family");
  EXPECT_EQ(table.rows[2][0], "mean");
  EXPECT_EQ(std::stod(table.rows[1][5]), c.families[1].ratio);
}

}  // namespace
}  // namespace foothold
