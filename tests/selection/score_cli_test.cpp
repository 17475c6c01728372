// End-to-end runs of `foothold score`.
#include <gtest/gtest.h>

#include <cmath>

#include "foothold/core/csv_table.hpp"
#include "foothold/grid/map_io.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"
#include "selection/selection_fixtures.hpp"

namespace foothold {
namespace {

using testing::CliRun;
using testing::runCli;

constexpr int kExitBadInput = 2;

class ScoreCli : public ::testing::Test {
 protected:
  void SetUp() override {
    saveHeightGrid(testing::stepMap(30, 0.015), dir / "step.csv");
    // A K1,K2 surface penalising K2, learned through the tool.
    testing::CoefficientBox box;
    box.lower = {-0.05, 0.0, 2.0, 0.0};
    box.upper = {0.05, 0.1, 3.1, 0.05};
    saveSampleSet(testing::makeSyntheticSamples(
                      2000, 0.001, [](const TerrainCoefficients& k) { return 0.05 + 3 * k.k2; },
                      testing::kSyntheticSeed, box),
                  dir / "samples.csv");
    const CliRun learned =
        runCli(dir, "learn --samples '" + (dir / "samples.csv").string() +
                        "' --inputs K1,K2 --degree 1 --bins 6 --folds 0 --out '" +
                        (dir / "surface.json").string() + "'");
    ASSERT_EQ(learned.exit_code, 0) << learned.err;
  }
  CliRun score(const std::string& extra, const std::string& map = "step.csv") {
    return runCli(dir, "score --map '" + (dir / map).string() + "' --out '" +
                           (dir / "scores.csv").string() + "' " + extra);
  }

  testing::ScratchDirectory dir;
};

TEST_F(ScoreCli, LearnedSurfaceChoosesAFlatCellOffTheEdge) {
  const CliRun run =
      score("--surface '" + (dir / "surface.json").string() + "' --nominal 0.15,0.15");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("chosen cell i=30 j=31"), std::string::npos) << run.out;
  const CsvTable t = readCsvTable(dir / "scores.csv");
  ASSERT_EQ(t.rows.size(), 225u);
  EXPECT_EQ(t.header.size(), 12u);
  const std::size_t chosen = t.requireColumn("chosen");
  int count = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][chosen] == "1") {
      ++count;
      EXPECT_EQ(t.number(r, t.requireColumn("K2")), 0.0);
      EXPECT_EQ(t.number(r, t.requireColumn("j")), 31);
    }
  }
  EXPECT_EQ(count, 1);
}

TEST_F(ScoreCli, BaselinesRunAndWindowAndKApply) {
  for (const char* selector : {"nominal", "random", "heuristic"}) {
    const CliRun run = score(std::string("--selector ") + selector +
                             " --nominal 0.15,0.15 --window 9 --seed 3 --foot-dir 0.1,0,-1");
    ASSERT_EQ(run.exit_code, 0) << selector << ": " << run.err;
    EXPECT_NE(run.out.find(std::string(selector) + " planner: chosen cell"), std::string::npos)
        << run.out;
    EXPECT_EQ(readCsvTable(dir / "scores.csv").rows.size(), 81u) << selector;
  }
  EXPECT_NE(score("--selector nominal --nominal 0.15,0.15").out.find("i=30 j=30"),
            std::string::npos);
  // Q = P + k·K4: the two runs differ by exactly 8·K4 in every cell.
  const std::string surface = "--surface '" + (dir / "surface.json").string() + "'";
  ASSERT_EQ(score(surface + " --nominal 0.15,0.15 --k 0").exit_code, 0);
  const CsvTable k0 = readCsvTable(dir / "scores.csv");
  ASSERT_EQ(score(surface + " --nominal 0.15,0.15 --k 8").exit_code, 0);
  const CsvTable k8 = readCsvTable(dir / "scores.csv");
  for (std::size_t r = 0; r < k8.rows.size(); ++r) {
    EXPECT_NEAR(k8.number(r, 8) - k0.number(r, 8), 8 * k8.number(r, 7), 1e-12);
  }
}

TEST_F(ScoreCli, NoAcceptableCellIsAResultNotAnError) {
  testing::writeText(dir / "unknown.csv", "nan,nan,nan\nnan,nan,nan\nnan,nan,nan\n");
  const CliRun run = score("--surface '" + (dir / "surface.json").string() +
                               "' --nominal 0.005,0.005 --resolution 0.005",
                           "unknown.csv");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("no acceptable cell"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("unknown 225"), std::string::npos) << run.out;
  const CliRun strict =
      score("--surface '" + (dir / "surface.json").string() + "' --nominal 0.15,0.15 --q-max 0.01");
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_NE(strict.out.find("q_above_max 225"), std::string::npos) << strict.out;
}

TEST_F(ScoreCli, CertaintyGridExcludesCells) {
  HeightGrid certainty(testing::testGeometry(), 5.0);
  certainty(30, 31) = 0.0;
  saveHeightGrid(certainty, dir / "step.certainty.csv");
  const CliRun run =
      score("--surface '" + (dir / "surface.json").string() +
            "' --nominal 0.15,0.15 --certainty '" + (dir / "step.certainty.csv").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out.find("i=30 j=31"), std::string::npos) << run.out;
  const CsvTable t = readCsvTable(dir / "scores.csv");
  EXPECT_EQ(t.rows[7 * 15 + 8][t.requireColumn("excluded")], "low_certainty");
}

TEST_F(ScoreCli, BadInputExitsTwo) {
  const std::string surface = "--surface '" + (dir / "surface.json").string() + "'";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {surface + " --selector random --nominal 0.15,0.15", "exclude each other"},
      {"--selector magic --nominal 0.15,0.15", "magic"},
      {"--nominal 0.15,0.15", "--surface"},
      {surface + " --nominal 0.15,x", "--nominal"},
      {surface + " --nominal 0.15,0.15 --window 14", "odd"},
      {surface + " --nominal 0.15,0.15 --foot-dir 0,0,0", "foot direction"},
      {"--surface /nonexistent.json --nominal 0.15,0.15", "nonexistent"},
  };
  for (const auto& [arguments, message] : cases) {
    const CliRun run = score(arguments);
    EXPECT_EQ(run.exit_code, kExitBadInput) << arguments;
    EXPECT_NE(run.err.find(message), std::string::npos) << arguments << ": " << run.err;
  }
  const CliRun no_map = score(surface + " --nominal 0.15,0.15", "missing.csv");
  EXPECT_EQ(no_map.exit_code, kExitBadInput);
  testing::writeText(dir / "small.csv", "1,1\n1,1\n");
  const CliRun mismatch =
      score(surface + " --nominal 0.15,0.15 --certainty '" + (dir / "small.csv").string() + "'");
  EXPECT_EQ(mismatch.exit_code, kExitBadInput) << mismatch.out;
}

}  // namespace
}  // namespace foothold
