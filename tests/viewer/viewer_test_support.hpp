// Support for the viewer tests: running the built tool (with Mesa's
// software renderer; no leak check of Mesa in sanitizer builds), a
// short recorded walk shared by a test suite, and image checks that tell a
// drawn scene from an empty or flat image.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "foothold/viewer/rgb_image.hpp"
#include "support/cli_runner.hpp"

namespace foothold::testing_support {

namespace fs = std::filesystem;

using foothold::test_support::CliResult;

using foothold::test_support::renderEnvironment;

/// Runs `prefix foothold arguments` (shell syntax) in the render environment.
inline CliResult runCli(const std::string& arguments, const std::string& prefix = "") {
  return foothold::test_support::runCli(arguments, renderEnvironment() + prefix);
}

/// A short walk on rough terrain, recorded once per test suite.
class RecordedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() /
            ("foothold_viewer_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_suite()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    run_ = root_ / "run";
    const CliResult walk =
        runCli("walk --kind rough --path \"forward 0.05\" --seed 1 --out " + run_.string());
    walk_ok_ = walk.exit_code == 0;
    walk_output_ = walk.output;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  void SetUp() override { ASSERT_TRUE(walk_ok_) << walk_output_; }

  static inline fs::path root_;
  static inline fs::path run_;
  static inline bool walk_ok_ = false;
  static inline std::string walk_output_;
};

/// What a drawn scene must show.
struct ImageSummary {
  int orange = 0;          ///< trunk-coloured pixels
  int blue = 0;            ///< leg-coloured pixels
  int distinct = 0;        ///< distinct colours (quantised to 5 bits per channel)
  double terrain_luma_sd;  ///< spread of brightness over terrain-like pixels
  int terrain = 0;         ///< terrain-like pixels (greens and tans)
};

inline ImageSummary summarise(const RgbImage& image) {
  ImageSummary s{};
  std::set<int> colours;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    const int r = image.rgb[i], g = image.rgb[i + 1], b = image.rgb[i + 2];
    colours.insert(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
    // Trunk (0.95, 0.50, 0.10) under any lighting: red dominant, green about half.
    if (r > 120 && b < 0.3 * r && g > 0.35 * r && g < 0.7 * r) ++s.orange;
    // Legs (0.15, 0.35, 0.90): blue dominant.
    if (b > 110 && r < 0.4 * b && g < 0.6 * b) ++s.blue;
    // Terrain ramp: green/tan, red and green close, blue lower.
    if (g >= b && std::abs(r - g) < 60 && b < 0.85 * g && g > 40) {
      const double luma = 0.299 * r + 0.587 * g + 0.114 * b;
      sum += luma;
      sum2 += luma * luma;
      ++s.terrain;
    }
  }
  s.distinct = static_cast<int>(colours.size());
  const double mean = s.terrain > 0 ? sum / s.terrain : 0.0;
  s.terrain_luma_sd =
      s.terrain > 1 ? std::sqrt(std::max(0.0, sum2 / s.terrain - mean * mean)) : 0.0;
  return s;
}

/// The checks of a scene image: the robot's colours present, a shaded
/// terrain, not one flat colour.
inline void expectScene(const RgbImage& image, const std::string& what) {
  const ImageSummary s = summarise(image);
  const int pixels = image.width * image.height;
  EXPECT_GT(s.orange, pixels / 400) << what << ": too few trunk-orange pixels";
  EXPECT_GT(s.blue, pixels / 400) << what << ": too few leg-blue pixels";
  EXPECT_GT(s.terrain, pixels / 10) << what << ": too little terrain";
  EXPECT_GT(s.terrain_luma_sd, 8.0) << what << ": the terrain is not shaded";
  EXPECT_GT(s.distinct, 200) << what << ": too few colours";
}

}  // namespace foothold::testing_support
