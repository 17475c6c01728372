// End-to-end tests of `foothold collect`, `merge`, `evaluate` and `scenario`:
// the built tool run as a user runs it, its files read back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using testing_support::readFile;
using testing_support::runCli;
using testing_support::ScratchDirectory;

class ExperimentCommands : public ScratchDirectory {
 protected:
  std::string collect(const std::string& args, const fs::path& out) {
    const auto r = runCli("collect --strategy random --trials 2 --distance 0.08 --seed 5 " + args +
                          " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }
};

TEST_F(ExperimentCommands, CollectStopsResumesShardsAndMerges) {
  collect("--jobs 2", dir_ / "whole.csv");
  EXPECT_NE(collect("--stop-after 1 --jobs 1", dir_ / "r.csv").find("--resume"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "r.csv"));
  const auto again = runCli("collect --strategy random --trials 2 --distance 0.08 --seed 5 --out " +
                            (dir_ / "r.csv").string());
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  EXPECT_NE(collect("--resume", dir_ / "r.csv").find("1 resumed"), std::string::npos);
  EXPECT_EQ(readFile(dir_ / "r.csv"), readFile(dir_ / "whole.csv"));

  collect("--shard 1/2", dir_ / "a.csv");
  collect("--shard 2/2", dir_ / "b.csv");
  const auto merged = runCli("merge " + (dir_ / "b.csv").string() + " " +
                             (dir_ / "a.csv").string() + " --out " + (dir_ / "m.csv").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("(complete)"), std::string::npos) << merged.output;
  EXPECT_EQ(readFile(dir_ / "m.csv"), readFile(dir_ / "whole.csv"));

  // Parts of another seed are refused.
  const auto other = runCli(
      "collect --strategy random --trials 3 --distance 0.08 --seed 6 "
      "--shard 2/2 --out " +
      (dir_ / "c.csv").string());
  ASSERT_EQ(other.exit_code, 0) << other.output;
  const auto refused = runCli("merge " + (dir_ / "a.csv").string() + " " +
                              (dir_ / "c.csv").string() + " --out " + (dir_ / "x.csv").string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.output.find("seed"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.csv"));
}

TEST_F(ExperimentCommands, BadInputExitsTwo) {
  for (const std::string args :
       {"collect --strategy grid --out x.csv", "collect --strategy random --shard 3/2 --out x.csv",
        "collect --strategy primitives --heights 0.01,0.09 --out x.csv",
        "evaluate --samples-random only.csv --out d", "scenario hills --out d",
        "collect --strategy random --trials 0 --out x.csv",
        "collect --strategy random --jobs -1 --out x.csv", "evaluate --jobs -1 --out d",
        "collect --strategy families --families stones,pits --out x.csv"}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  }
}

// The training pipeline end to end on a tiny plan: four family scenes, a fixed
// learner, two folds; the model records its validation, command and data
// digest, a rerun reuses the data and gives the same file, and the model
// walks as a planner.
TEST_F(ExperimentCommands, TrainWritesAValidatedModelThatWalks) {
  const fs::path model = dir_ / "model.json";
  const std::string args = "train --out " + model.string() +
                           " --sources families --family-trials 4 --basis hinge --knots 2 "
                           "--lambda 0.1 --folds 2 --k-walks 1 --k-candidates 2,0.5 "
                           "--inputs drop_r15mm,k2_5x5,K3,K4 --jobs 2";
  const auto r = runCli(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("held-out r2"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(model));
  EXPECT_TRUE(fs::exists(dir_ / "model.data" / "samples-families.csv"));
  const auto doc = nlohmann::json::parse(readFile(model));
  EXPECT_EQ(doc["kind"], "foothold.slip_model");
  ASSERT_TRUE(doc["validation"].is_object());
  EXPECT_EQ(doc["validation"]["folds"], 2);
  EXPECT_GT(doc["validation"]["n"].get<int>(), 10);
  EXPECT_NE(doc["training"]["command"].get<std::string>().find("--family-trials 4"),
            std::string::npos);
  EXPECT_EQ(doc["training"]["data_digest"].get<std::string>().rfind("fnv1a64:", 0), 0U);
  // k chosen by one walk per family and candidate, among the candidates given.
  ASSERT_TRUE(doc["selection"].is_object()) << doc.dump();
  EXPECT_EQ(doc["selection"]["walks"], 10);
  EXPECT_EQ(doc["selection"]["candidates"], nlohmann::json::parse("[2.0, 0.5]"));
  EXPECT_NE(doc["training"]["command"].get<std::string>().find("--k-candidates 2,0.5"),
            std::string::npos);
  EXPECT_EQ(doc["inputs"], nlohmann::json::parse(R"(["drop_r15mm", "k2_5x5", "K3", "K4"])"));
  EXPECT_NE(r.output.find("train: k = "), std::string::npos) << r.output;

  const std::string first = readFile(model);
  const auto again = runCli(args);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(readFile(model), first);

  const auto walk = runCli("walk --kind rough --terrain-seed 3 --path 'forward 0.1' --planner " +
                           model.string() + " --out " + (dir_ / "walk").string());
  ASSERT_EQ(walk.exit_code, 0) << walk.output;
  const auto summary = nlohmann::json::parse(readFile(dir_ / "walk" / "summary.json"));
  EXPECT_EQ(summary["planner"], "learned");

  for (const std::string bad :
       {"train --out x.json --family-trials 0", "train --out x.json --sources grid",
        "train --out x.json --basis spline", "train --out x.json --folds 1 --sources families"}) {
    const auto b = runCli(bad);
    EXPECT_EQ(b.exit_code, 2) << bad << "\n" << b.output;
  }
}

// Boosted trees and a round of on-policy collection on a tiny plan: the
// second collection walks with the first model, the final model is fitted
// on both and is a version-2 file of trees that walks as a planner.
TEST_F(ExperimentCommands, TrainWithAPolicyRoundCollectsWithItsOwnModel) {
  const fs::path model = dir_ / "trees.json";
  const auto r = runCli("train --out " + model.string() +
                        " --sources families --family-trials 4 --basis boosted-trees --trees 20 "
                        "--depth 2 --folds 2 --policy-rounds 1 --k-walks 0 --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("families-policy1 with the model of round 0"), std::string::npos)
      << r.output;
  const fs::path policy_samples = dir_ / "trees.data" / "samples-families-policy1.csv";
  ASSERT_TRUE(fs::exists(policy_samples));
  const auto protocol = nlohmann::json::parse(readFile(policy_samples.string() + ".json"));
  EXPECT_EQ(protocol.dump().find("\"learned\"") != std::string::npos, true) << protocol.dump();
  const auto doc = nlohmann::json::parse(readFile(model));
  EXPECT_EQ(doc["format_version"], 2);
  EXPECT_EQ(doc["basis"]["kind"], "boosted_trees");
  EXPECT_EQ(doc["basis"]["forest"].size(), 20U);
  EXPECT_EQ(doc["training"]["groups"], 8);  // four trials of each collection
  EXPECT_NE(doc["training"]["command"].get<std::string>().find("--policy-rounds 1"),
            std::string::npos);
  EXPECT_FALSE(doc.contains("selection"));  // --k-walks 0: the selector's default k

  const auto walk = runCli("walk --kind rough --terrain-seed 3 --path 'forward 0.1' --planner " +
                           model.string() + " --out " + (dir_ / "walk-trees").string());
  ASSERT_EQ(walk.exit_code, 0) << walk.output;
}

// A decision surface reads its K1..K4 from the sensor map smoothed unless
// the map config says none; the walk's summary names the setting, and it
// changes the walk.
TEST_F(ExperimentCommands, WalkTakesTheMapConfigOfItsSensorMap) {
  {
    std::ofstream samples(dir_ / "samples.csv");
    samples << "K1,K2,K3,K4,slip\n";
    for (int i = 0; i < 60; ++i) {
      const double k1 = 0.001 * (i % 9 - 4), k2 = 0.0005 * i;
      samples << k1 << ',' << k2 << ",3,0," << 0.05 + 8.0 * k1 + 2.0 * k2 << '\n';
    }
  }
  const auto learn =
      runCli("learn --samples " + (dir_ / "samples.csv").string() +
             " --inputs K1,K2 --degree 1 --folds 0 --out " + (dir_ / "s.json").string());
  ASSERT_EQ(learn.exit_code, 0) << learn.output;
  const std::string walk = "walk --kind rough --terrain-seed 2 --path 'forward 0.1' --planner " +
                           (dir_ / "s.json").string() + " --map-source sensor --seed 3 --out ";
  const auto smoothed_run = runCli(walk + (dir_ / "smoothed").string());
  ASSERT_EQ(smoothed_run.exit_code, 0) << smoothed_run.output;
  {
    std::ofstream config(dir_ / "map.yaml");
    config << "coefficient_smoothing: none\n";
  }
  const auto raw =
      runCli(walk + (dir_ / "raw").string() + " --map-config " + (dir_ / "map.yaml").string());
  ASSERT_EQ(raw.exit_code, 0) << raw.output;
  const auto smoothed = nlohmann::json::parse(readFile(dir_ / "smoothed" / "summary.json"));
  const auto unsmoothed = nlohmann::json::parse(readFile(dir_ / "raw" / "summary.json"));
  EXPECT_EQ(smoothed["coefficient_smoothing"], "binomial3");
  EXPECT_EQ(unsmoothed["coefficient_smoothing"], "none");
  EXPECT_NE(readFile(dir_ / "smoothed" / "stances.csv"), readFile(dir_ / "raw" / "stances.csv"));
}

TEST_F(ExperimentCommands, EvaluateLearnsFourSurfacesAndWritesFig7) {
  // Sample files as `collect` writes them (collection itself is tested above):
  // slip rising with K2 and with the tilt of the normal K3.
  for (const char* name : {"random.csv", "prim.csv"}) {
    std::ofstream samples(dir_ / name);
    samples << "K1,K2,K3,K4,slip,trial\n";
    for (int i = 0; i < 200; ++i) {
      const double k1 = 0.001 * (i % 9 - 4), k2 = 0.0002 * i, k3 = 2.6 + 0.005 * (i % 97);
      samples << k1 << ',' << k2 << ',' << k3 << ",0.01," << 0.05 + 2.0 * k2 + 0.1 * (3.14 - k3)
              << ',' << i << '\n';
    }
  }
  const fs::path out = dir_ / "eval";
  const auto r =
      runCli("evaluate --runs 1 --distance 0.08 --degree 1 --samples-random " +
             (dir_ / "random.csv").string() + " --samples-primitives " +
             (dir_ / "prim.csv").string() + " --plots /nonexistent --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no figure"), std::string::npos) << r.output;
  const std::string csv = readFile(out / "fig7.csv");
  std::vector<std::string> lines;
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 9u) << csv;
  EXPECT_EQ(lines[0],
            "condition,runs,mean_total_slip,std_total_slip,mean_slip,falls,steps_not_achievable");
  const std::vector<std::string> names{
      "flat",        "nominal",       "random",          "heuristic",
      "random-K1K2", "random-K1K2K3", "primitives-K1K2", "primitives-K1K2K3"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(lines[i + 1].substr(0, names[i].size() + 3), names[i] + ",1,") << lines[i + 1];
  }
  for (const std::string name : {"random-K1K2", "primitives-K1K2K3"}) {
    EXPECT_TRUE(fs::exists(out / "surfaces" / (name + ".json"))) << name;
  }
  // A saved surface drives `foothold walk`.
  const auto walk = runCli("walk --kind flat --path \"forward 0.04\" --seed 1 --planner " +
                           (out / "surfaces" / "random-K1K2.json").string() + " --out " +
                           (dir_ / "walk").string());
  EXPECT_EQ(walk.exit_code, 0) << walk.output;
  EXPECT_NE(walk.output.find("walk (learned"), std::string::npos) << walk.output;
}

TEST_F(ExperimentCommands, RockyScenarioWritesBothWalksAndItsNumbers) {
  // A surface to walk with: slip rising with K2, fitted with degree 1.
  {
    std::ofstream samples(dir_ / "samples.csv");
    samples << "K1,K2,K3,K4,slip\n";
    for (int i = 0; i < 40; ++i) {
      const double k1 = 0.001 * (i % 7 - 3), k2 = 0.002 * i;
      samples << k1 << ',' << k2 << ",3,0," << 0.05 + 2.0 * k2 << '\n';
    }
  }
  const auto learn =
      runCli("learn --samples " + (dir_ / "samples.csv").string() +
             " --inputs K1,K2 --degree 1 --folds 0 --out " + (dir_ / "s.json").string());
  ASSERT_EQ(learn.exit_code, 0) << learn.output;
  const fs::path out = dir_ / "rocky";
  // The scenario also draws its walks in 3-D (OpenGL): the render environment.
  const auto r = runCli("scenario rocky --seed 2 --path \"forward 0.08; turn 10\" --surface " +
                            (dir_ / "s.json").string() + " --out " + out.string(),
                        test_support::renderEnvironment());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* run : {"nominal", "learned"}) {
    for (const char* file : {"trajectory.csv", "stances.csv", "summary.json"}) {
      EXPECT_TRUE(fs::exists(out / run / file)) << run << "/" << file;
    }
  }
  EXPECT_TRUE(fs::exists(out / "terrain.csv"));
  EXPECT_TRUE(fs::exists(out / "path.csv"));
  const nlohmann::json j = nlohmann::json::parse(readFile(out / "rocky.json"));
  EXPECT_EQ(j.at("terrain").at("seed"), 2);
  EXPECT_GT(j.at("terrain").at("tallest_rock_m").get<double>(), 0.13);
  EXPECT_NEAR(j.at("nominal").at("commanded_heading_deg").get<double>(), 10.0, 1e-9);
  EXPECT_EQ(j.at("path"), "forward 0.08; turn 10");
  EXPECT_EQ(j.at("learned").at("planner"), "learned");
  EXPECT_EQ(j.at("nominal").at("planner"), "nominal");
  for (const char* key :
       {"fell", "final_heading_deg", "max_orientation_error_deg", "highest_foothold_m"}) {
    EXPECT_TRUE(j.at("learned").contains(key)) << key;
  }
  // With matplotlib the three figures are drawn; without, the numbers stand alone.
  if (r.output.find("figure problem") == std::string::npos) {
    for (const char* png : {"fig8.png", "fig9.png", "fig10.png"}) {
      EXPECT_GT(fs::file_size(out / png), 1000u) << png;
    }
  }
}

TEST_F(ExperimentCommands, ASignalStopsTheRockyScenarioWithoutResults) {
  // A long path, so that the walks are running when the signal comes; the
  // surface is one of the fuzzers' seeds (a fitted K1,K2 surface).
  const fs::path out = dir_ / "rocky";
  const std::string surface =
      std::string(FOOTHOLD_SOURCE_DIR) + "/tests/fuzz/corpus/fuzz_model_json/surface_k1k2.json";
  const test_support::CliResult run = test_support::runCliAndTerminate(
      "scenario rocky --path \"forward 3\" --surface " + surface + " --out " + out.string(),
      out.string(), 0.5);
  const std::string& output = run.output;
  EXPECT_NE(output.find("rocky scenario interrupted by a signal"), std::string::npos) << output;
  EXPECT_EQ(run.exit_code, 2) << output;
  EXPECT_FALSE(fs::exists(out / "rocky.json"));
  EXPECT_FALSE(fs::exists(out / "nominal" / "summary.json"));
}
}  // namespace
}  // namespace foothold
