// End-to-end runs of `foothold learn` and `foothold predict`.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "foothold/learning/csv_table.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::CliRun;
using testing::runCli;
using testing::ScratchDirectory;

constexpr int kExitBadInput = 2;

class LearningCli : public ::testing::Test {
 protected:
  void SetUp() override {
    saveSampleSet(testing::makeSyntheticSamples(4000, 0.02, testing::knownSlipPolynomial(3)),
                  dir / "samples.csv");
  }
  CliRun learn(const std::string& extra) {
    return runCli(dir, "learn --samples '" + (dir / "samples.csv").string() + "' --out '" +
                           (dir / "surface.json").string() + "' " + extra);
  }

  ScratchDirectory dir;
};

TEST_F(LearningCli, LearnFitsAndPrintsStatistics) {
  const CliRun run = learn("--inputs K1,K2,K3 --bins 8 --degree 3");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* key : {"training points", "rank              20", "rms residual",
                          "condition number", "training bounds"}) {
    EXPECT_NE(run.out.find(key), std::string::npos) << key << "\n" << run.out;
  }
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  EXPECT_EQ(surface.degree(), 3);
  EXPECT_EQ(surface.trainingPoints().bins_per_axis, 8);
  EXPECT_EQ(surface.trainingPoints().sample_count, 4000u);
  const auto truth = testing::knownSlipPolynomial(3);
  const TerrainCoefficients middle{0.0, 0.04, 2.5, 0.0};
  EXPECT_NEAR(surface.evaluate(middle), truth(middle), 0.01);
}

TEST_F(LearningCli, LearnDefaultsAndSubsetsOfInputs) {
  const CliRun run = learn("--inputs K2,K4");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  EXPECT_EQ(surface.degree(), FitOptions{}.degree);
  EXPECT_EQ(surface.trainingPoints().bins_per_axis, DiscretiserParams{}.bins_per_axis);
  EXPECT_EQ(surface.inputs(), parseInputList("K2,K4"));
}

TEST_F(LearningCli, LearnBadInputExitsTwoWithAMessage) {
  CliRun run = learn("--inputs K1,K2,K7");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("K7"), std::string::npos) << run.err;

  run = learn("--inputs K1,K2,K3 --bins 2 --degree 4");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("too few points"), std::string::npos) << run.err;

  testing::writeText(dir / "samples.csv", "K1,K2,K3,K4,slip\n0,0,3,0,0.1\n0,0,3,0,oops\n");
  run = learn("--inputs K1,K2");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("samples.csv:3"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "surface.json"));

  run = runCli(dir, "learn --samples /nonexistent.csv --inputs K1 --out x.json");
  EXPECT_EQ(run.exit_code, kExitBadInput);
}

TEST_F(LearningCli, PredictWritesPAndInBoundsAndCopiesColumns) {
  ASSERT_EQ(learn("--inputs K1,K2 --degree 2").exit_code, 0);
  testing::writeText(dir / "p.csv",
                     "name,K2,K1\n"
                     "inside,0.04,0.0\n"
                     "outside,0.5,0.0\n"
                     "unknown,nan,0.0\n");
  const CliRun run =
      runCli(dir, "predict --surface '" + (dir / "surface.json").string() + "' --samples '" +
                      (dir / "p.csv").string() + "' --out '" + (dir / "pred.csv").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const CsvTable pred = readCsvTable(dir / "pred.csv");
  ASSERT_EQ(pred.header, (std::vector<std::string>{"name", "K2", "K1", "P", "in_bounds"}));
  ASSERT_EQ(pred.rows.size(), 3u);
  EXPECT_EQ(pred.rows[1][0], "outside");
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  const double p0 = surface.evaluate(TerrainCoefficients{0.0, 0.04, 0.0, 0.0});
  EXPECT_EQ(std::bit_cast<std::uint64_t>(pred.number(0, 3)), std::bit_cast<std::uint64_t>(p0));
  EXPECT_EQ(pred.rows[0][4], "1");
  EXPECT_EQ(pred.rows[1][4], "0");
  EXPECT_EQ(pred.rows[2][3], "nan");
  EXPECT_EQ(pred.rows[2][4], "0");

  // Predicting the prediction replaces P and in_bounds rather than adding copies.
  const CliRun again = runCli(dir, "predict --surface '" + (dir / "surface.json").string() +
                                       "' --samples '" + (dir / "pred.csv").string() + "' --out '" +
                                       (dir / "pred2.csv").string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(readCsvTable(dir / "pred2.csv").header, pred.header);
}

TEST_F(LearningCli, PredictBadInputExitsTwo) {
  ASSERT_EQ(learn("--inputs K1,K2,K3 --degree 2").exit_code, 0);
  testing::writeText(dir / "p.csv", "K1,K2\n0,0\n");
  CliRun run =
      runCli(dir, "predict --surface '" + (dir / "surface.json").string() + "' --samples '" +
                      (dir / "p.csv").string() + "' --out '" + (dir / "pred.csv").string() + "'");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("missing column 'K3'"), std::string::npos) << run.err;

  testing::writeText(dir / "p.csv", "K1,K2,K3\n0,0,3\n0,x,3\n");
  run = runCli(dir, "predict --surface '" + (dir / "surface.json").string() + "' --samples '" +
                        (dir / "p.csv").string() + "' --out '" + (dir / "pred.csv").string() + "'");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("p.csv:3"), std::string::npos) << run.err;

  testing::writeText(dir / "bad.json", "{\"format_version\": 99}");
  run = runCli(dir, "predict --surface '" + (dir / "bad.json").string() + "' --samples '" +
                        (dir / "p.csv").string() + "' --out '" + (dir / "pred.csv").string() + "'");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("newer foothold"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "pred.csv"));
}

}  // namespace
}  // namespace foothold
