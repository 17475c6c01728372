// The figure tool: a missing script or interpreter is a message, a failing
// script reports its exit status and error output.
#include "foothold/experiments/plot_tool.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using testing_support::ScratchDirectory;

class PlotTool : public ScratchDirectory {};

TEST_F(PlotTool, AMissingScriptIsReportedInWords) {
  const PlotToolStatus s = findPlotTool(dir_ / "no-such-script");
  EXPECT_FALSE(s.tool);
  EXPECT_NE(s.problem.find("no-such-script"), std::string::npos) << s.problem;
}

TEST_F(PlotTool, FindsTheSourceTreeScriptAndRunsScripts) {
  if (::access("/usr/bin/python3", X_OK) != 0) GTEST_SKIP() << "no /usr/bin/python3";
  const PlotToolStatus found = findPlotTool();
  if (!found.tool) GTEST_SKIP() << found.problem;  // no matplotlib here
  EXPECT_EQ(found.tool->script, fs::path(FOOTHOLD_SOURCE_DIR) / "scripts" / "plots");

  foothold::PlotTool tool = *found.tool;
  tool.script = dir_ / "script.py";
  std::ofstream(tool.script) << "import sys\nprint('to stderr', file=sys.stderr)\n"
                                "sys.exit(0 if sys.argv[1] == 'ok' else 3)\n";
  EXPECT_EQ(runPlot(tool, {"ok", "it's quoted"}), "");
  const std::string failed = runPlot(tool, {"fig7", "--out", "x.png"});
  EXPECT_NE(failed.find("fig7"), std::string::npos) << failed;
  EXPECT_NE(failed.find("exit 3"), std::string::npos) << failed;
  EXPECT_NE(failed.find("to stderr"), std::string::npos) << failed;
}

}  // namespace
}  // namespace foothold
