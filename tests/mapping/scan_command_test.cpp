// End-to-end tests of `foothold scan`: the built tool runs on a terrain file
// the test writes, and its outputs are read back.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "foothold/grid/map_io.hpp"
#include "mapping/test_terrains.hpp"
#include "support/cli_runner.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using RunResult = test_support::CliResult;
using test_support::runCli;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class ScanCommand : public test_support::ScratchTest {
 protected:
  void SetUp() override {
    ScratchTest::SetUp();
    // 0.6 m × 0.3 m of flat ground at 5 mm with a 3 cm box, origin (1, 2).
    terrain_ = test::planeTerrain(61, 120, 0.005, 0.0, 0.0, 0.0, Eigen::Vector2d(1.0, 2.0));
    test::addBox(terrain_, 1.4475, 1.5025, 2.0975, 2.2025, 0.03);
    terrain_path_ = dir_ / "box.csv";
    saveHeightGrid(terrain_, terrain_path_);
  }

  std::string scanArguments(const fs::path& out, const std::string& extra = "") const {
    return "scan --terrain " + terrain_path_.string() + " --speed 0.1 --out " + out.string() + " " +
           extra;
  }

  fs::path terrain_path_;
  HeightGrid terrain_;
};

TEST_F(ScanCommand, WritesTheMapItsCertaintyAndASummary) {
  const fs::path out = dir_ / "map.csv";
  const RunResult run = runCli(scanArguments(out, "--seed 3"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("scan (cas filter, seed 3)"), std::string::npos) << run.output;

  const HeightGrid map = loadHeightGrid(out);
  const HeightGrid certainty = loadHeightGrid(dir_ / "map.certainty.csv");
  ASSERT_TRUE(map.geometry().sameAs(terrain_.geometry()));
  ASSERT_TRUE(certainty.geometry().sameAs(terrain_.geometry()));
  std::size_t known = 0;
  std::size_t unknown = 0;
  for (std::size_t k = 0; k < map.values().size(); ++k) {
    const double h = map.values()[k];
    const double c = certainty.values()[k];
    EXPECT_TRUE(c >= 0.0 && c <= 15.0 && c == std::floor(c));
    if (std::isnan(h)) {
      ++unknown;
      EXPECT_EQ(c, 0.0);
    } else {
      ++known;
      EXPECT_NEAR(h, terrain_.values()[k], 0.035);
    }
  }
  EXPECT_GT(known, 1000u);
  EXPECT_GT(unknown, 1000u);  // the first 0.37 m are never under the stripe

  const nlohmann::json summary = nlohmann::json::parse(readText(dir_ / "map.json"));
  for (const char* key :
       {"rms_error_m", "max_error_m", "p95_error_m", "known_fraction", "artifacts_injected",
        "artifacts_surviving", "holes_filled", "frames", "points", "filter", "seed"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_EQ(summary["filter"], "cas");
  EXPECT_EQ(summary["seed"], 3);
  // Default path: 5 cm inside each end of the 0.595 m centre line, 4 mm per frame.
  EXPECT_EQ(summary["frames"], static_cast<int>(std::floor(0.495 / 0.004)) + 1);
  EXPECT_GT(summary["known_fraction"].get<double>(), 0.8);
  EXPECT_LE(summary["known_fraction"].get<double>(), 1.0);
  EXPECT_LT(summary["rms_error_m"].get<double>(), 0.005);
  EXPECT_EQ(summary["known_cells"].get<std::size_t>(), known);
}

TEST_F(ScanCommand, SameSeedSameFilesAndTheFilterSwitchWorks) {
  ASSERT_EQ(runCli(scanArguments(dir_ / "a.csv", "--seed 5")).exit_code, 0);
  ASSERT_EQ(runCli(scanArguments(dir_ / "b.csv", "--seed 5")).exit_code, 0);
  EXPECT_EQ(readText(dir_ / "a.csv"), readText(dir_ / "b.csv"));

  const RunResult plain = runCli(scanArguments(dir_ / "plain.csv", "--seed 5 --filter none"));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const nlohmann::json summary = nlohmann::json::parse(readText(dir_ / "plain.json"));
  EXPECT_EQ(summary["filter"], "none");
  EXPECT_EQ(summary["holes_filled"], 0);
  EXPECT_NE(readText(dir_ / "a.csv"), readText(dir_ / "plain.csv"));
}

TEST_F(ScanCommand, HonoursThePathAndTheSensorConfig) {
  const fs::path sensor = dir_ / "sensor.yaml";
  std::ofstream(sensor) << "frame_rate: 10\nprojector: {points_per_stripe: 50}\n";
  const RunResult run = runCli(scanArguments(
      dir_ / "m.csv", "--start 1.05,2.1 --end 1.255,2.1 --sensor " + sensor.string()));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json summary = nlohmann::json::parse(readText(dir_ / "m.json"));
  EXPECT_EQ(summary["frames"], 21);  // 0.205 m at 1 cm per frame
  EXPECT_LE(summary["points"].get<int>(), 21 * 50);
  EXPECT_GT(summary["points"].get<int>(), 10 * 50);
}

TEST_F(ScanCommand, BadInputIsReportedWithExitCodeTwo) {
  const fs::path out = dir_ / "m.csv";
  const fs::path sensor = dir_ / "bad.yaml";
  std::ofstream(sensor) << "projector: {pitch: 30}\n";
  RunResult run = runCli(scanArguments(out, "--sensor " + sensor.string()));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("projector.pitch: unknown key"), std::string::npos) << run.output;

  EXPECT_EQ(runCli(scanArguments(out, "--filter median")).exit_code, 2);
  EXPECT_EQ(runCli(scanArguments(out, "--start 1,2,3")).exit_code, 2);
  EXPECT_EQ(runCli(scanArguments(out, "--speed -1")).exit_code, 2);
  EXPECT_EQ(runCli(scanArguments(dir_ / "m.txt")).exit_code, 2);
  run = runCli("scan --terrain " + (dir_ / "missing.csv").string() + " --out " + out.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("missing.csv"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

// A sensor carried 1 m above the ground returns no ray: the line says so in
// words (no "nan %") and a warning names the cause; the map is written, every
// cell unknown, as a scan that saw nothing is a result, not an error.
TEST_F(ScanCommand, AScanThatMeasuresNothingSaysSo) {
  const fs::path out = dir_ / "map.csv";
  const RunResult run = runCli(scanArguments(out, "--trunk-height 1"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(" 0 points"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("no known cell to compare with the terrain"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("nan"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("warning: the sensor measured no point"), std::string::npos)
      << run.output;
  const HeightGrid map = loadHeightGrid(out);
  for (double h : map.values())
    EXPECT_TRUE(std::isnan(h));
}

}  // namespace
}  // namespace foothold
