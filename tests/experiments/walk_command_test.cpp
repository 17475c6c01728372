// End-to-end tests of `foothold walk`: the built tool is run as a user would
// run it; its files are read back.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "foothold/grid/map_io.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "support/cli_runner.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using RunResult = test_support::CliResult;
using test_support::runCli;

class WalkCommand : public test_support::ScratchTest {};

nlohmann::json readSummary(const fs::path& walk_dir) {
  std::ifstream in(walk_dir / "summary.json");
  return nlohmann::json::parse(in);
}

TEST_F(WalkCommand, WalksAGeneratedTerrainAndWritesItsResults) {
  const fs::path out = dir_ / "run";
  const RunResult run =
      runCli("walk --kind flat --seed 4 --path \"forward 0.08; turn 10\" --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("completed"), std::string::npos) << run.output;
  ASSERT_TRUE(fs::exists(out / "trajectory.csv"));
  ASSERT_TRUE(fs::exists(out / "stances.csv"));
  const nlohmann::json j = readSummary(out);
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 4u);
  EXPECT_EQ(j["fell"], false);
  EXPECT_EQ(j["end"], "completed");
  EXPECT_NEAR(j["commanded_heading_deg"].get<double>(), 10.0, 1e-9);
  EXPECT_EQ(j["simulation"]["solver"], "direct");  // the defaults of configs/simulation.yaml
  EXPECT_NEAR(j["simulation"]["time_step_s"].get<double>(), 1.0 / 150.0, 1e-15);
}

// A path of no length ends before any stance is measured: the line says so
// instead of printing a NaN mean slip, and summary.json has no number for it.
TEST_F(WalkCommand, AWalkWithoutAMeasuredStanceSaysSo) {
  const fs::path out = dir_ / "run";
  const RunResult run =
      runCli("walk --kind flat --seed 1 --path \"forward 0\" --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("no stance's slip measured"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("nan"), std::string::npos) << run.output;
  const nlohmann::json summary = readSummary(out);
  EXPECT_EQ(summary["slip_samples"], 0);
  EXPECT_FALSE(summary["mean_slip"].is_number()) << summary["mean_slip"];
}

TEST_F(WalkCommand, TakesTheEngineSettingsFromASimulationFile) {
  const fs::path sim = dir_ / "sim.yaml";
  std::ofstream(sim) << "direct_solver: false\nsolver_iterations: 7\ntime_step: 0.002\n";
  const fs::path out = dir_ / "run";
  const RunResult run = runCli("walk --kind flat --seed 2 --path \"forward 0.04\" --sim " +
                               sim.string() + " --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["simulation"]["solver"], "quickstep");
  EXPECT_EQ(j["simulation"]["solver_iterations"], 7);
  EXPECT_DOUBLE_EQ(j["simulation"]["time_step_s"].get<double>(), 0.002);

  std::ofstream(sim) << "solver_iterations: 7\nsubsteps: 4\n";
  const fs::path bad_out = dir_ / "bad";
  const RunResult bad = runCli("walk --kind flat --seed 2 --path \"forward 0.04\" --sim " +
                               sim.string() + " --out " + bad_out.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("substeps: unknown key"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(bad_out / "summary.json"));
}

TEST_F(WalkCommand, WalksATerrainFileFromAGivenStart) {
  TerrainRequest request;
  request.kind = TerrainKind::kFlat;
  request.size = Eigen::Vector2d(0.8, 0.8);
  const fs::path map = dir_ / "flat.csv";
  saveHeightGrid(generateTerrain(request), map);
  const fs::path out = dir_ / "run";
  const RunResult run = runCli("walk --terrain " + map.string() +
                               " --start 0.4,0.4,90 --path \"forward 0.04\" --select-at "
                               "before-swing --planner heuristic --out " +
                               out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["seeded"], false);  // no --seed: a drawn seed, reported
  EXPECT_NEAR(j["start"]["yaw_deg"].get<double>(), 90.0, 1e-9);
  EXPECT_EQ(j["select_at"], "before-swing");
  EXPECT_EQ(j["planner"], "heuristic");
}

// SIGTERM (a scheduler, `kill`) or SIGINT (Ctrl-C) mid-walk: the walk ends
// at once, nothing is written, and the exit status says interrupted.
TEST_F(WalkCommand, ASignalStopsALongWalkWithoutResults) {
  const fs::path out = dir_ / "run";
  const RunResult run = test_support::runCliAndTerminate(
      "walk --kind rough --seed 1 --path \"forward 3\" --out " + out.string(), out.string(), 0.3);
  const std::string& output = run.output;
  EXPECT_NE(output.find("walk: stopped by a signal"), std::string::npos) << output;
  EXPECT_EQ(run.exit_code, 130) << output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "stances.csv"));
}

TEST_F(WalkCommand, BadArgumentsAreErrorsWithoutResults) {
  const fs::path out = dir_ / "run";
  for (const std::string& args :
       {std::string("walk --kind nowhere --out "), std::string("walk --out "),
        std::string("walk --kind flat --path \"jump 1\" --out "),
        std::string("walk --kind flat --planner clever --out "),
        std::string("walk --kind flat --map-source lidar --out "),
        std::string("walk --kind flat --start 0.1,0.1 --out "),
        std::string("walk --kind flat --robot /nonexistent.yaml --out "),
        std::string("walk --kind flat --sim /nonexistent.yaml --out ")}) {
    const RunResult run = runCli(args + out.string());
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.output;
    EXPECT_NE(run.output.find("error"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << args;
  }
}

}  // namespace
}  // namespace foothold
