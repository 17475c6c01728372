// End-to-end tests of `foothold terrain`: the built tool is run as a user
// would run it, and its files are read back with the grid module.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "foothold/grid/map_io.hpp"
#include "foothold/terrain/terrain_family.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "support/cli_runner.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using RunResult = test_support::CliResult;
using test_support::runCli;

class TerrainCommand : public test_support::ScratchTest {};

TEST_F(TerrainCommand, WritesACsvMapWithSidecarEqualToTheLibrarysGrid) {
  const fs::path out = dir_ / "hill.csv";
  const RunResult run = runCli(
      "terrain --kind hill --height 0.03 --yaw-deg 45 --size-m 0.3,0.2 "
      "--origin 1,2 --out " +
      out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("41 x 61"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("resolution 0.005 m"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("max 0.0300 m"), std::string::npos) << run.output;
  ASSERT_TRUE(fs::exists(out));
  ASSERT_TRUE(fs::exists(sidecarPath(out)));

  const HeightGrid loaded = loadHeightGrid(out);
  TerrainRequest request;
  request.kind = TerrainKind::kHill;
  request.height = 0.03;
  request.yaw = std::numbers::pi / 4;
  request.size = Eigen::Vector2d(0.3, 0.2);
  request.origin = Eigen::Vector2d(1.0, 2.0);
  const HeightGrid expected = generateTerrain(request);
  ASSERT_TRUE(loaded.geometry().sameAs(expected.geometry()));
  for (std::size_t k = 0; k < expected.values().size(); ++k) {
    ASSERT_NEAR(loaded.values()[k], expected.values()[k], 1e-12);
  }
}

TEST_F(TerrainCommand, WritesAPngMapThatLoadsBackWithinQuantisation) {
  const fs::path out = dir_ / "rough.png";
  const RunResult run =
      runCli("terrain --kind rough --seed 5 --size-m 0.5,0.4 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("seed 5"), std::string::npos) << run.output;
  ASSERT_TRUE(fs::exists(sidecarPath(out)));
  const HeightGrid loaded = loadHeightGrid(out);
  TerrainRequest request;
  request.kind = TerrainKind::kRough;
  request.seed = 5;
  request.size = Eigen::Vector2d(0.5, 0.4);
  const HeightGrid expected = generateTerrain(request);
  ASSERT_TRUE(loaded.geometry().sameAs(expected.geometry()));
  const double step = 0.03 / 65534.0;  // amplitude over the PNG's levels
  for (std::size_t k = 0; k < expected.values().size(); ++k) {
    ASSERT_NEAR(loaded.values()[k], expected.values()[k], step) << k;
  }
}

TEST_F(TerrainCommand, RockyDefaultsGiveTheMockUp) {
  const fs::path out = dir_ / "rocky.csv";
  const RunResult run = runCli("terrain --kind rocky --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("301 x 301"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("max 0.1500 m"), std::string::npos) << run.output;
}

TEST_F(TerrainCommand, FamilyWritesTheScenePrintsItsPoseAndParameters) {
  const fs::path out = dir_ / "stones.csv";
  const RunResult run = runCli("terrain --family stones-deep --seed 3 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const FamilyScene expected = generateFamilyScene(TerrainFamily::kStonesDeep, 3);
  for (const std::string text :
       {"family stones-deep (seed 3)", "201 x 281", "resolution 0.005 m", "start x 0.300 m",
        "y 0.500 m", "yaw 0.0 deg", "path \"forward 0.6\"",
        "stone_side_min=", "gap_depth=", "top_amplitude="}) {
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
  }
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << "one line";
  ASSERT_TRUE(fs::exists(sidecarPath(out)));
  const HeightGrid loaded = loadHeightGrid(out);
  ASSERT_TRUE(loaded.geometry().sameAs(expected.heights.geometry()));
  for (std::size_t k = 0; k < expected.heights.values().size(); ++k) {
    ASSERT_NEAR(loaded.values()[k], expected.heights.values()[k], 1e-12);
  }
}

TEST_F(TerrainCommand, MixedFamilyNamesTheFamilyOfEachBand) {
  const fs::path out = dir_ / "mixed.csv";
  const RunResult run = runCli("terrain --family mixed --seed 2 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const FamilyScene scene = generateFamilyScene(TerrainFamily::kMixed, 2);
  for (const FamilyParameter& p : scene.parameters) {
    if (!p.name.ends_with(".family")) continue;
    const std::string named =
        p.name + "=" + std::to_string(static_cast<int>(p.value)) + " (" +
        std::string(toString(kAllTerrainFamilies[static_cast<std::size_t>(p.value)])) + ")";
    EXPECT_NE(run.output.find(named), std::string::npos) << named << "\n" << run.output;
  }
}

TEST_F(TerrainCommand, RockyFamilyHasThePapersPathAndMap) {
  const fs::path out = dir_ / "rocky.png";
  const RunResult run = runCli("terrain --family rocky --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("301 x 301"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("seed 1"), std::string::npos) << "default seed\n" << run.output;
  EXPECT_NE(run.output.find("forward 0.5; left 0.06; turn 45; forward 0.1"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("tallest_rock_height=0.15"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(TerrainCommand, FamilyRefusesTheKindsKnobsAndNeedsExactlyOneOfKindAndFamily) {
  const std::string out = (dir_ / "x.csv").string();
  struct Case {
    std::string arguments;
    std::string message;
  };
  const Case cases[] = {
      {"--family stones --out " + out, "unknown terrain family 'stones'"},
      {"--family rough --height 0.02 --out " + out, "--height does not apply to --family"},
      {"--family slope --yaw-deg 10 --out " + out, "--yaw-deg does not apply"},
      {"--family pits --size-m 1,1 --out " + out, "--size-m does not apply"},
      {"--family pits --resolution 0.005 --out " + out, "--resolution does not apply"},
      {"--family pits --origin 0,0 --out " + out, "--origin does not apply"},
      {"--family stairs --centre 1,1 --out " + out, "--centre does not apply"},
      {"--family rubble --feature-size 0.05 --out " + out, "--feature-size does not apply"},
      {"--family rough --kind rough --out " + out, "exclude each other"},
      {"--seed 2 --out " + out, "--kind KIND or --family NAME"},
      {"--family rough --out " + (dir_ / "x.txt").string(), ".csv or .png"},
  };
  for (const Case& c : cases) {
    const RunResult run = runCli("terrain " + c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.arguments << "\n" << run.output;
  }
  EXPECT_FALSE(fs::exists(out)) << "nothing is written on bad input";
  const RunResult unknown = runCli("terrain --family stones --out " + out);
  EXPECT_NE(unknown.output.find("stones-shallow"), std::string::npos) << "lists the families";
}

TEST_F(TerrainCommand, BadArgumentsExitTwoWithAMessage) {
  const std::string out = (dir_ / "x.csv").string();
  struct Case {
    std::string arguments;
    std::string message;
  };
  const Case cases[] = {
      {"--kind cliff --out " + out, "unknown terrain kind 'cliff'"},
      {"--kind hill --resolution -0.005 --out " + out, "resolution"},
      {"--kind hill --height 0.05 --out " + out, "height"},
      {"--kind step-edge --height -0.01 --out " + out, "height"},
      {"--kind rocky --height 0.1 --out " + out, "height"},
      {"--kind hill --size-m 0.5 --out " + out, "--size-m"},
      {"--kind hill --out " + (dir_ / "x.txt").string(), ".csv or .png"},
      {"--kind hill --out " + (dir_ / "missing" / "x.csv").string(), "does not exist"},
      {"--kind hill", "--out"},
  };
  for (const Case& c : cases) {
    const RunResult run = runCli("terrain " + c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << c.arguments << "\n" << run.output;
  }
  EXPECT_FALSE(fs::exists(out)) << "nothing is written on bad input";
  const RunResult unknown = runCli("terrain --kind cliff --out " + out);
  EXPECT_NE(unknown.output.find("step-edge"), std::string::npos) << "lists the valid kinds";
}

TEST_F(TerrainCommand, HelpStatesUnitsAndDefaults) {
  const RunResult run = runCli("terrain --help");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* text : {"--kind", "--height", "[m]", "--yaw-deg", "[deg]", "--seed", "--size-m",
                           "--resolution", "default 0.005", "--origin", "--out", "rocky", "stairs",
                           "--family", "stones-deep", "mixed"}) {
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
  }
}

}  // namespace
}  // namespace foothold
