// End-to-end runs of `foothold learn` and `foothold predict`.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>

#include "foothold/core/csv_table.hpp"
#include "foothold/learning/cross_validation.hpp"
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
    // 40 trials of 100 stances, with the trial column of a collected file.
    saveSampleSet(testing::makeTrialSamples(40, 100, 0.02, testing::knownSlipPolynomial(3)),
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
  // Without validation nothing is searched: the defaults of the library.
  const CliRun run = learn("--inputs K2,K4 --folds 0");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  EXPECT_EQ(surface.degree(), FitOptions{}.degree);
  EXPECT_EQ(surface.trainingPoints().bins_per_axis, DiscretiserParams{}.bins_per_axis);
  EXPECT_EQ(surface.ridgeLambda(), 0.0);
  EXPECT_EQ(surface.inputs(), parseInputList("K2,K4"));
  EXPECT_FALSE(surface.validation().has_value());
  EXPECT_NE(run.out.find("validation        none (--folds 0)"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("hyperparameter search"), std::string::npos) << run.out;
}

// printf-style formatting of one number, as the tool prints it.
std::string printed(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

// The value after `key` on the line of `text` that holds it.
std::string valueAfter(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return "(no " + key + ")";
  const auto start = at + key.size();
  return text.substr(start, text.find_first_of(",\n ", start) - start);
}

TEST_F(LearningCli, LearnSearchesTheHyperparametersByValidationByDefault) {
  const CliRun run = learn("--inputs K1,K2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("hyperparameter search: 64 candidates (degree 1,2,3,4 x bins 5,8,10,15 x "
                         "ridge 0,0.001,0.01,0.1), grouped 5-fold cross-validation by trial "
                         "(seed 1, 40 groups)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("  rank  degree  bins   ridge        r2      rmse  spearman  outside"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("<- chosen"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("more validated candidates"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  chosen: the simplest (lowest degree, then fewest bins, then largest "
                         "ridge) of those within 0.001 of the best r2\n"),
            std::string::npos)
      << run.out;
  // The existing lines stay.
  for (const char* key : {"decision surface: degree ", "  training points   ", "  rms residual  ",
                          "  training bounds   ", "  predictions       clamped"}) {
    EXPECT_NE(run.out.find(key), std::string::npos) << key << "\n" << run.out;
  }
  EXPECT_NE(run.out.find("  hyperparameters   degree, bins and ridge chosen by validation (64 "
                         "candidates)\n"),
            std::string::npos)
      << run.out;
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  ASSERT_TRUE(surface.validation().has_value());
  const SurfaceValidation& v = *surface.validation();
  EXPECT_EQ(v.folds, 5);
  EXPECT_EQ(v.group_by, "trial");
  EXPECT_EQ(v.n, 4000u);
  EXPECT_EQ(v.candidates, 64);
  EXPECT_TRUE(v.degree_searched && v.bins_searched && v.ridge_searched);
  // The printed numbers are the record's, and the chosen row is the first.
  EXPECT_EQ(valueAfter(run.out, "held-out quality  rmse "), printed("%.6g", v.rmse));
  EXPECT_EQ(valueAfter(run.out, ", r2 "), printed("%.4f", v.r2));
  EXPECT_EQ(valueAfter(run.out, ", Spearman "), printed("%.4f", v.spearman));
  EXPECT_EQ(valueAfter(run.out, ", n "), "4000");
  const std::string first_row = "     1  " + printed("%6.0f", surface.degree()) + "  " +
                                printed("%4.0f", surface.trainingPoints().bins_per_axis) + "  " +
                                printed("%6g", surface.ridgeLambda()) + "  " +
                                printed("%8.4f", v.r2);
  EXPECT_NE(run.out.find(first_row), std::string::npos) << first_row << "\n" << run.out;
  // Slip is a cubic in K1, K2, K3 with little noise: K1, K2 explain most of it.
  EXPECT_GT(v.r2, 0.5);
  EXPECT_GE(surface.degree(), 2);
}

TEST_F(LearningCli, LearnValidatesGivenHyperparametersWithoutSearching) {
  const CliRun run = learn("--inputs K1,K2,K3 --bins 8 --degree 3 --ridge 0.001 --cv-seed 9");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out.find("hyperparameter search"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  hyperparameters   given"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  ridge lambda      0.001"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  validation        grouped 5-fold cross-validation by trial (seed 9, "
                         "40 groups)"),
            std::string::npos)
      << run.out;
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  EXPECT_EQ(surface.ridgeLambda(), 0.001);
  ASSERT_TRUE(surface.validation().has_value());
  const SurfaceValidation& v = *surface.validation();
  EXPECT_EQ(v.candidates, 1);
  EXPECT_FALSE(v.degree_searched || v.bins_searched || v.ridge_searched);
  EXPECT_EQ(v.seed, 9u);
  // The record is the library's cross-validation of the same settings.
  FitOptions fit{3};
  fit.ridge_lambda = 0.001;
  const CrossValidation cv = crossValidate(
      loadSampleSet(dir / "samples.csv", parseInputList("K1,K2,K3")), parseInputList("K1,K2,K3"),
      {8}, fit, {.folds = 5, .group_by = "trial", .seed = 9});
  EXPECT_EQ(std::bit_cast<std::uint64_t>(v.r2), std::bit_cast<std::uint64_t>(cv.quality.r2));
  EXPECT_EQ(v.rmse, cv.quality.rmse);
  // The truth is this cubic with noise σ = 0.02: held-out rmse near σ.
  EXPECT_NEAR(v.rmse, 0.02, 0.004);
}

TEST_F(LearningCli, LearnSearchesOnlyWhatIsNotGivenAndMarksFailedCandidates) {
  // Two bins per axis in three inputs give at most 8 points: degree 2 and up
  // cannot be fitted without a penalty.
  const CliRun run = learn("--inputs K1,K2,K3 --bins 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("16 candidates (degree 1,2,3,4 x bins 2 x ridge 0,0.001,0.01,0.1)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("     -       2     2       0  failed: cross-validation fold 1 of 5"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("too few points"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("degree and ridge chosen by validation (16 candidates), the rest given"),
            std::string::npos)
      << run.out;
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  EXPECT_EQ(surface.trainingPoints().bins_per_axis, 2);
  EXPECT_FALSE(surface.validation()->bins_searched);
  EXPECT_TRUE(surface.validation()->degree_searched);
}

TEST_F(LearningCli, LearnGroupsByAnyColumnOrBySample) {
  CliRun run = learn("--inputs K1,K2 --degree 2 --bins 8 --ridge 0 --group-by leg --folds 3");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("grouped 3-fold cross-validation by leg (seed 1, 6 groups)"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(DecisionSurface::load(dir / "surface.json").validation()->group_by, "leg");

  // A file without a trial column: an error by default, per-sample folds on request.
  saveSampleSet(testing::makeSyntheticSamples(600, 0.02, testing::knownSlipPolynomial(3)),
                dir / "samples.csv");
  std::filesystem::remove(dir / "surface.json");
  run = learn("--inputs K1,K2 --degree 2 --bins 8 --ridge 0");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("foothold: error: cross-validation groups the samples by column 'trial'"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("--group-by none"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "surface.json"));
  run = learn("--inputs K1,K2 --degree 2 --bins 8 --ridge 0 --group-by none");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("5-fold cross-validation over single samples (seed 1)"), std::string::npos)
      << run.out;
  const DecisionSurface surface = DecisionSurface::load(dir / "surface.json");
  EXPECT_TRUE(surface.validation()->group_by.empty());
  EXPECT_EQ(surface.validation()->n, 600u);
}

TEST_F(LearningCli, LearnBadValidationOptionsExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--folds 1", "--folds: 1 is not a number of folds"},
      {"--folds -2", "--folds: -2 is not a number of folds"},
      {"--ridge -0.1", "--ridge: -0.1 is not a finite number >= 0"},
      {"--ridge nan", "--ridge: must be a finite number, got 'nan'"},
      {"--ridge inf", "--ridge: must be a finite number, got 'inf'"},
      {"--folds 41", "only 40 distinct values of 'trial'"},
      {"--group-by terrain_seed", "column 'terrain_seed'"},
  };
  for (const auto& [option, message] : cases) {
    const CliRun run = learn("--inputs K1,K2 " + option);
    EXPECT_EQ(run.exit_code, kExitBadInput) << option;
    EXPECT_NE(run.err.find("foothold: error: "), std::string::npos) << option << ": " << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << option << ": " << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "surface.json")) << option;
  }
  // A fold whose fit fails fails the run and is named: K3 varies in trial 7
  // only, so the fold that holds trial 7 out trains on a constant K3.
  SampleSet samples = testing::makeTrialSamples(10, 30, 0.02, testing::knownSlipPolynomial(3));
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (samples.labels[2 * s] != "7") samples.samples[s].k.k3 = 3.0;
  }
  saveSampleSet(samples, dir / "samples.csv");
  const int fold = assignFolds(samples, {}).group_folds[7] + 1;  // keys "0".."9" sort as numbers
  const CliRun run = learn("--inputs K1,K2,K3 --bins 4 --degree 1 --ridge 0");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(
      run.err.find("foothold: error: cross-validation fold " + std::to_string(fold) +
                   " of 5 (training on 240 samples of 8 groups): input K3 has the same value"),
      std::string::npos)
      << run.err;
}

TEST_F(LearningCli, LearnBadInputExitsTwoWithAMessage) {
  CliRun run = learn("--inputs K1,K2,K7");
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("K7"), std::string::npos) << run.err;

  run = learn("--inputs K1,K2,K3 --bins 2 --degree 4 --ridge 0");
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
