// The command line's one contract for bad input, over every kind of bad
// value: exit 2 and a line "foothold: error: ..." naming the option, before
// any work is done. Out-of-range numbers (nan, inf, 1e309), zero or negative
// counts, absurd sizes, and options that the rest of the command line would
// silently ignore.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

using testing_support::runCli;
using testing_support::ScratchDirectory;

struct BadInput {
  std::string arguments;  ///< after `foothold`; MAP is replaced by a terrain file
  std::string names;      ///< what the error message must contain
};

class ExitCodeContract : public ScratchDirectory {};

TEST_F(ExitCodeContract, EveryBadValueIsExitTwoWithTheToolsErrorLine) {
  const std::string map = (dir_ / "map.csv").string();
  ASSERT_EQ(runCli("terrain --kind flat --size-m 0.4,0.4 --out " + map).exit_code, 0);
  const std::string out = (dir_ / "out").string();
  const std::vector<BadInput> cases = {
      // Not finite, whatever the option.
      {"terrain --kind rough --height nan --out OUT.csv", "--height"},
      {"terrain --kind rough --resolution inf --out OUT.csv", "--resolution"},
      {"terrain --kind rough --yaw-deg 1e309 --out OUT.csv", "--yaw-deg"},
      {"scan --terrain MAP --speed -inf --out OUT.csv", "--speed"},
      {"walk --kind flat --approach-scan nan --out OUT", "--approach-scan"},
      {"evaluate --distance nan --out OUT", "--distance"},
      {"evaluate --planner nominal --out OUT", "--planner"},
      {"render OUT --distance nan --out OUT", "--distance"},
      // Counts: zero or negative is an error, not a default.
      {"collect --strategy primitives --trials 0 --out OUT.csv", "--trials"},
      {"collect --strategy primitives --jobs -1 --out OUT.csv", "--jobs"},
      {"gauntlet --jobs -2 --out OUT", "--jobs"},
      {"train --family-trials 0 --out OUT.json", "--family-trials"},
      // Out of range or absurd.
      {"scan --terrain MAP --trunk-height 5 --out OUT.csv", "trunk height"},
      {"features --map MAP --resolution 1e12 --foot-dir 0,0,-1 --nominal 0.2,0.2 --out OUT.csv",
       "resolution"},
      {"collect --strategy primitives --distance -1 --out OUT.csv", "distance"},
      {"walk --kind flat --approach-scan 11 --out OUT", "approach_scan"},
      {"walk --kind flat --map-config MAP --out OUT", "--map-source sensor"},
      {"walk --kind flat --map-source sensor --map-config MAP --out OUT", "map config"},
      // Options the command would otherwise ignore.
      {"collect --strategy families --distance 0.3 --out OUT.csv", "--distance"},
      {"train --degree 2 --out OUT.json", "--basis"},
      {"train --lambda 0.1 --out OUT.json", "--basis"},
      {"train --trees 20 --out OUT.json", "--basis"},
      {"train --learners all --basis hinge --out OUT.json", "--learners"},
      {"train --policy-rounds 11 --out OUT.json", "--policy-rounds"},
      {"train --k-walks -1 --out OUT.json", "--k-walks"},
      {"train --k-candidates 1,2,1 --out OUT.json", "k candidate 1 given twice"},
      {"train --k-candidates 1,-2 --out OUT.json", "candidate -2"},
      {"train --k-candidates 1,,2 --out OUT.json", "--k-candidates"},
      {"train --k-candidates 1,two --out OUT.json", "--k-candidates"},
      {"train --k-walks 0 --k-candidates 1,2 --out OUT.json", "--k-walks 0"},
      {"train --inputs K3,heigth --out OUT.json", "heigth"},
      {"train --inputs K3,,K4 --out OUT.json", "--inputs"},
      {"train --no-walk-penalties --basis hinge --out OUT.json", "--no-walk-penalties"},
      {"train --families pits,nowhere --out OUT.json", "nowhere"},
      {"train --gait /nonexistent/steps.yaml --out OUT.json", "cannot read gait file"},
      {"train --families pits,,stairs --out OUT.json", "--families"},
      {"train --families pits,stairs,pits --out OUT.json", "pits given twice"},
      {"train --sources families,,random --out OUT.json", "--sources: empty item"},
      {"train --sources families,random,families --out OUT.json", "families given twice"},
      {"score --map MAP --selector heuristic --nominal 0.2,0.2 --k 4 --out OUT.csv", "--k"},
      {"score --map MAP --selector heuristic --nominal 0.2,0.2 --min-certainty 3 --out OUT.csv",
       "--certainty"},
  };
  for (BadInput c : cases) {
    for (const auto& [token, value] : {std::pair{"MAP", map}, std::pair{"OUT", out}}) {
      for (std::size_t at = c.arguments.find(token); at != std::string::npos;
           at = c.arguments.find(token, at + value.size())) {
        c.arguments.replace(at, std::string(token).size(), value);
      }
    }
    const auto run = runCli(c.arguments);
    EXPECT_EQ(run.exit_code, 2) << c.arguments << "\n" << run.output;
    EXPECT_EQ(run.output.rfind("foothold: error: ", 0), 0u) << c.arguments << "\n" << run.output;
    EXPECT_NE(run.output.find(c.names), std::string::npos) << c.arguments << "\n" << run.output;
  }
}

// A stopped reproduction's journal in OUT, without --resume: refused before
// any work, with the way to continue.
TEST_F(ExitCodeContract, AStoppedReproductionIsNotContinuedWithoutResume) {
  std::filesystem::create_directories(dir_ / "out" / "gauntlet");
  std::ofstream(dir_ / "out" / "gauntlet" / "gauntlet.journal") << "{}\n";
  const auto run = runCli("reproduce --quick --out " + (dir_ / "out").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_EQ(run.output.rfind("foothold: error: ", 0), 0u) << run.output;
  EXPECT_NE(run.output.find("gauntlet.journal"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--resume"), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "samples-random.csv"));
}

}  // namespace
}  // namespace foothold
