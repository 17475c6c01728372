// End-to-end tests of the interactive viewer under Xvfb (no GPU: Mesa's
// software renderer): `foothold view RUN --screenshot FILE --after-frames N`
// and the live viewer of `foothold walk --view`, each checked through the
// image the viewer itself saves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "foothold/viewer/rgb_image.hpp"
#include "viewer_test_support.hpp"

namespace foothold {
namespace {

using namespace testing_support;

// xvfb-run starts a virtual X server for the one command (package xvfb,
// installed by scripts/install-deps); a missing xvfb-run fails the test.
// The search for a free display starts at a number of its own per test
// process, so tests running in parallel (ctest -j) do not race for one.
std::string xvfb() {
  return "xvfb-run -a -n " + std::to_string(100 + ::getpid() % 800) +
         " -s \"-screen 0 1024x768x24\"";
}

class ViewCommand : public RecordedRun {};

TEST_F(ViewCommand, ScreenshotShowsTheRobotOnAShadedTerrain) {
  const fs::path shot = root_ / "view.png";
  const CliResult r = runCli("view " + run_.string() + " --width 800 --height 600 --screenshot " +
                                 shot.string() + " --after-frames 3",
                             xvfb());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RgbImage image = loadPng(shot);
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 600);
  expectScene(image, "view --screenshot");
}

TEST_F(ViewCommand, LiveWalkShowsTheRobotAndStillWritesItsResults) {
  const fs::path out = root_ / "live";
  const fs::path shot = root_ / "live.png";
  const CliResult r =
      runCli("walk --kind rough --path \"forward 0.03\" --seed 2 --view --screenshot " +
                 shot.string() + " --after-frames 3 --out " + out.string(),
             xvfb());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("completed"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "recording.bin.gz"));
  expectScene(loadPng(shot), "walk --view --screenshot");
}

TEST_F(ViewCommand, LiveWalkWithoutADisplayWarnsAndStillWritesItsResults) {
  const fs::path out = root_ / "live_no_display";
  const CliResult r =
      runCli("walk --kind flat --path \"forward 0.02\" --seed 2 --view --out " + out.string(),
             "env -u DISPLAY -u WAYLAND_DISPLAY");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "recording.bin.gz"));
}

TEST_F(ViewCommand, MissingRunDirectoryExitsTwoBeforeOpeningAWindow) {
  // No Xvfb: the error comes before any window is needed.
  const CliResult r = runCli("view " + (root_ / "no_such_run").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace foothold
