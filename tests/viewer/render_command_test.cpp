// End-to-end tests of `foothold render`: a short recorded walk is drawn
// without a window (EGL, Mesa's software renderer: no GPU needed) and the
// PNG is checked for the robot's colours and a shaded terrain; run
// directories with missing or corrupt files exit 2 with a clear message.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "foothold/viewer/rgb_image.hpp"
#include "viewer_test_support.hpp"

namespace foothold {
namespace {

using namespace testing_support;

class RenderCommand : public RecordedRun {};

// The image checks themselves reject what they must: a flat image, and a
// terrain-coloured gradient without a robot.
TEST(SceneImageChecks, RejectFlatImagesAndImagesWithoutTheRobot) {
  RgbImage flat{64, 64, std::vector<std::uint8_t>(64 * 64 * 3, 128)};
  const ImageSummary f = summarise(flat);
  EXPECT_EQ(f.orange, 0);
  EXPECT_EQ(f.blue, 0);
  EXPECT_LT(f.distinct, 2);
  RgbImage terrain = flat;
  for (int i = 0; i < 64 * 64; ++i) {
    const auto k = static_cast<std::size_t>(i) * 3;
    terrain.rgb[k] = static_cast<std::uint8_t>(60 + i % 120);
    terrain.rgb[k + 1] = static_cast<std::uint8_t>(80 + i % 120);
    terrain.rgb[k + 2] = static_cast<std::uint8_t>(30 + (i / 64) % 40);
  }
  const ImageSummary t = summarise(terrain);
  EXPECT_GT(t.terrain, 64 * 64 / 2);
  EXPECT_GT(t.terrain_luma_sd, 8.0);
  EXPECT_EQ(t.orange, 0);
  EXPECT_EQ(t.blue, 0);
}

TEST_F(RenderCommand, DrawsTheRobotOnAShadedTerrain) {
  const fs::path out = root_ / "render_time";
  const CliResult r = runCli("render " + run_.string() +
                             " --time 1.0 --width 640 --height 400 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("render: 1 image of 640 x 400 px"), std::string::npos) << r.output;
  const RgbImage image = loadPng(out / "frame_0000.png");
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 400);
  expectScene(image, "render --time 1.0");
}

TEST_F(RenderCommand, FramesSpreadOverTheRunAndLayersChangeTheImage) {
  const fs::path out = root_ / "render_frames";
  const CliResult r = runCli("render " + run_.string() +
                             " --frames 3 --width 320 --height 200 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"frame_0000.png", "frame_0001.png", "frame_0002.png"}) {
    const RgbImage image = loadPng(out / name);
    EXPECT_EQ(image.width, 320) << name;
  }
  EXPECT_FALSE(fs::exists(out / "frame_0003.png"));
  // The first and the last frame differ: the robot moved.
  EXPECT_NE(loadPng(out / "frame_0000.png").rgb, loadPng(out / "frame_0002.png").rgb);

  const fs::path k2 = root_ / "render_k2";
  const CliResult rk =
      runCli("render " + run_.string() + " --frames 1 --width 320 --height 200 --layer K2 --out " +
             k2.string());
  ASSERT_EQ(rk.exit_code, 0) << rk.output;
  const RgbImage height_image = loadPng(out / "frame_0002.png");
  const RgbImage k2_image = loadPng(k2 / "frame_0000.png");
  EXPECT_NE(height_image.rgb, k2_image.rgb);
}

TEST_F(RenderCommand, BadRunDirectoriesAndRequestsExitTwo) {
  const fs::path out = root_ / "render_bad";
  auto expectBad = [&](const std::string& args, const std::string& message) {
    const CliResult r = runCli("render " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  };
  expectBad((root_ / "no_such_run").string() + " --time 0", "does not exist");

  const fs::path empty = root_ / "empty_run";
  fs::create_directories(empty);
  expectBad(empty.string() + " --time 0", "has no recording.bin.gz");

  const fs::path corrupt = root_ / "corrupt_run";
  fs::create_directories(corrupt);
  fs::copy_file(run_ / "summary.json", corrupt / "summary.json",
                fs::copy_options::overwrite_existing);
  {
    std::ofstream garbage(corrupt / "recording.bin.gz", std::ios::binary);
    garbage << "definitely not a recording";
  }
  expectBad(corrupt.string() + " --time 0", "not valid gzip");

  const fs::path truncated = root_ / "truncated_run";
  fs::create_directories(truncated);
  fs::copy_file(run_ / "summary.json", truncated / "summary.json",
                fs::copy_options::overwrite_existing);
  {
    std::ifstream in(run_ / "recording.bin.gz", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream cut(truncated / "recording.bin.gz", std::ios::binary);
    cut << bytes.substr(0, bytes.size() / 2);
  }
  expectBad(truncated.string() + " --time 0", "truncated");

  const fs::path no_summary = root_ / "no_summary_run";
  fs::create_directories(no_summary);
  fs::copy_file(run_ / "recording.bin.gz", no_summary / "recording.bin.gz",
                fs::copy_options::overwrite_existing);
  expectBad(no_summary.string() + " --time 0", "has no summary.json");
  {
    std::ofstream bad(no_summary / "summary.json");
    bad << "{ not json";
  }
  expectBad(no_summary.string() + " --time 0", "is not valid JSON");

  expectBad(run_.string() + " --time 1000", "outside the recording");
  expectBad(run_.string(), "give --time T or --frames N");
  expectBad(run_.string() + " --time 0 --layer certainty", "has no sensor map");
  expectBad(run_.string() + " --time 0 --layer K9", "is not one of");
}

}  // namespace
}  // namespace foothold
