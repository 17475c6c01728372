// `foothold scenario rocky` adds a 3-D picture of each walk (renderOverview,
// the paper's Fig. 9 as an image): a short scenario with a hand-made surface
// must write both PNGs, each showing the robot on a shaded terrain, and the
// two must differ (different planners, different walks).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "foothold/viewer/rgb_image.hpp"
#include "viewer_test_support.hpp"

namespace foothold {
namespace {

using namespace testing_support;

class ScenarioImages : public RecordedRun {};

TEST_F(ScenarioImages, RockyScenarioWritesA3dPictureOfEachWalk) {
  // A plane in K1, K2 learned from a few hand-written samples: enough for the
  // learned planner to choose footholds.
  const fs::path samples = root_ / "scenario_samples.csv";
  {
    std::ofstream out(samples);
    out << "K1,K2,K3,K4,slip\n";
    for (int i = 0; i < 12; ++i) {
      const double k1 = -0.05 + 0.01 * i;
      const double k2 = 0.005 * (i % 5);
      out << k1 << ',' << k2 << ",3.0,0.01," << 0.05 + 2.0 * k2 + 0.5 * k1 * k1 << '\n';
    }
  }
  const fs::path surface = root_ / "scenario_surface.json";
  const CliResult learn =
      runCli("learn --samples " + samples.string() +
             " --inputs K1,K2 --degree 1 --bins 4 --folds 0 --out " + surface.string());
  ASSERT_EQ(learn.exit_code, 0) << learn.output;

  const fs::path out = root_ / "scenario";
  const CliResult r = runCli("scenario rocky --surface " + surface.string() +
                             " --path \"forward 0.08\" --jobs 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("3-D image"), std::string::npos) << r.output;
  for (const char* run : {"nominal", "learned"}) {
    EXPECT_TRUE(fs::exists(out / run / "recording.bin.gz")) << run;
    const RgbImage image = loadPng(out / (std::string("rocky-") + run + "-3d.png"));
    EXPECT_EQ(image.width, 1280) << run;
    expectScene(image, std::string("scenario 3-D picture, ") + run);
  }
  EXPECT_NE(loadPng(out / "rocky-nominal-3d.png").rgb, loadPng(out / "rocky-learned-3d.png").rgb);
  // No scratch directory is left behind.
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".render-"), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace foothold
