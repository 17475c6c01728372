// The whole reproduction on a tiny plan: every stage runs, the report holds
// every finding with a verdict and the data behind it.
#include "foothold/experiments/reproduction.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>

#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using testing_support::readFile;
using testing_support::ScratchDirectory;
using testing_support::smallPrimitiveProtocol;
using testing_support::smallRandomProtocol;

class Reproduction : public ScratchDirectory {};

TEST(ReproductionPlan, QuickIsSmallerThanFull) {
  const ReproductionPlan full = reproductionPlan(false, 3);
  const ReproductionPlan quick = reproductionPlan(true, 3);
  EXPECT_LT(quick.primitives.trialCount(), full.primitives.trialCount());
  EXPECT_LT(quick.random.trialCount(), full.random.trialCount());
  EXPECT_LT(quick.evaluation.runs * quick.evaluation.distance,
            full.evaluation.runs * full.evaluation.distance);
  EXPECT_EQ(full.primitives.seed, 3u);
  EXPECT_EQ(quick.evaluation.seed, 3u);
  EXPECT_EQ(full.rocky.path, "forward 0.5; left 0.06; turn 45; forward 0.1");
  EXPECT_EQ(full.gauntlet_walks, 10);
  EXPECT_EQ(quick.gauntlet_walks, 3);
}

// The tiny plan of these tests: every stage, a few seconds in all.
ReproductionPlan tinyPlan() {
  ReproductionPlan plan = reproductionPlan(true, 2);
  plan.random = smallRandomProtocol(1, 2);
  plan.primitives = smallPrimitiveProtocol(PrimitiveKind::kHill, 0.03, 0.0, 2);
  plan.primitives.primitives.heights = {0.0, 0.03};
  plan.learning.fit.degree = 1;
  plan.random.random.terrain_size = {1.0, 1.0};
  plan.evaluation.runs = 1;  // the verdict rules are tested in findings_test.cpp
  plan.evaluation.distance = 0.08;
  plan.evaluation.terrain_size = {1.0, 1.0};
  plan.rocky.path = "forward 0.08";
  plan.sensor_evaluation = false;
  plan.gauntlet_walks = 1;
  plan.gauntlet_families = {TerrainFamily::kBlocks};
  return plan;
}

ReproduceOptions tinyOptions(const fs::path& out) {
  ReproduceOptions options;
  options.out = out;
  options.plan = tinyPlan();
  options.plot_script = out.parent_path() / "no-plots";  // the numbers without figures
  options.jobs = 2;
  return options;
}

TEST_F(Reproduction, RunsEveryStageAndReportsEveryFinding) {
  const ReproduceOptions options = tinyOptions(dir_ / "out");

  const ReproduceResult r = reproducePaper(options);
  EXPECT_EQ(r.report, options.out / "report.md");
  ASSERT_GE(r.findings.size(), 9u);
  ASSERT_FALSE(r.problems.empty());
  EXPECT_NE(r.problems.front().find("no-plots"), std::string::npos);

  for (const char* file :
       {"report.md", "report.json", "fig7.csv", "fig7.json", "samples-random.csv",
        "samples-primitives.csv", "fig6-scores.csv", "rocky/rocky.json",
        "rocky/nominal/summary.json", "rocky/learned/summary.json", "surfaces/random-K1K2.json",
        "gauntlet/gauntlet.csv", "gauntlet/walks.csv", "gauntlet/report.md"}) {
    EXPECT_TRUE(fs::exists(options.out / file)) << file;
  }
  const std::string md = readFile(options.out / "report.md");
  const nlohmann::json j = nlohmann::json::parse(readFile(options.out / "report.json"));
  ASSERT_EQ(j.at("findings").size(), r.findings.size());
  for (std::size_t k = 0; k < r.findings.size(); ++k) {
    const Finding& f = r.findings[k];
    EXPECT_EQ(j.at("findings")[k].at("verdict"), std::string(toString(f.verdict)));
    EXPECT_FALSE(f.measured.empty()) << f.id;
    EXPECT_FALSE(f.rule.empty()) << f.id;
    EXPECT_NE(md.find("**" + std::string(toString(f.verdict)) + "**"), std::string::npos);
  }
  EXPECT_NE(md.find("## Findings"), std::string::npos);
  EXPECT_NE(md.find("## The terrain-family benchmark"), std::string::npos);
  // Every surface's validation on held-out trials is reported; this plan's
  // single random-terrain trial cannot be split into folds, and the report
  // says so instead of a number (fig7_evaluation_test covers the numbers).
  EXPECT_NE(md.find("held-out r²"), std::string::npos);
  EXPECT_NE(md.find("| not validated: cross-validation with 5 folds needs at least as many groups"),
            std::string::npos)
      << md;
  const nlohmann::json surface =
      nlohmann::json::parse(readFile(options.out / "surfaces/random-K1K2.json"));
  EXPECT_TRUE(surface.at("validation").is_null());
  const nlohmann::json& surfaces = j.at("surfaces");
  ASSERT_FALSE(surfaces.empty());
  EXPECT_NE(surfaces[0].at("validation_error").get<std::string>().find("groups"),
            std::string::npos);
  EXPECT_NE(md.find("| blocks | learned | 1 |"), std::string::npos) << md;
  // The shipped descriptor model walks the benchmark too, and its record is reported.
  EXPECT_NE(md.find("| blocks | learned-model | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("**The shipped descriptor model** (`learned.json`"), std::string::npos) << md;
  EXPECT_GT(j.at("shipped_model").at("validation").at("n").get<int>(), 0);
  // ... and Fig. 7, after the paper's conditions.
  EXPECT_NE(md.find("| learned-model | 1 |"), std::string::npos) << md;
  EXPECT_EQ(j.at("gauntlet"), "gauntlet/gauntlet.json");
  // One trial of random data cannot be cross-validated at any size: said so.
  EXPECT_EQ(j.at("learning_curve"), "learning-curve.csv");
  EXPECT_EQ(readFile(options.out / "learning-curve.csv").substr(0, 52),
            "surface,data,trials,samples,rmse,r2,spearman,error\n");
  EXPECT_NE(md.find("| random-K1K2 | too few trials |"), std::string::npos) << md;
  EXPECT_NE(md.find("not drawn"), std::string::npos);  // figures missing, said so
  EXPECT_EQ(j.at("plan"), "quick");
  for (const fs::path& journal : reproductionJournals(options.out))
    EXPECT_FALSE(fs::exists(journal)) << journal << " left after a finished run";
}

// A log that raises `stop` as the stage whose heading holds `marker` begins,
// as a signal arriving there would, and keeps what was logged.
class StopAtStage : public std::streambuf {
 public:
  StopAtStage(std::atomic<bool>& stop, std::string marker)
      : stop_(stop), marker_(std::move(marker)) {}
  std::string logged;

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return 0;
    line_ += static_cast<char>(c);
    if (c == '\n') {
      if (!marker_.empty() && line_.find(marker_) != std::string::npos) stop_ = true;
      logged += line_;
      line_.clear();
    }
    return c;
  }

 private:
  std::atomic<bool>& stop_;
  std::string marker_;
  std::string line_;
};

// A result file with its wall times taken out (they differ between any two runs).
nlohmann::json withoutWallTimes(nlohmann::json j) {
  if (j.is_object()) {
    for (const char* key : {"wall_time", "wall_time_s", "stage_wall_time_s"})
      j.erase(key);
    for (auto& [key, value] : j.items())
      value = withoutWallTimes(value);
  } else if (j.is_array()) {
    for (auto& value : j)
      value = withoutWallTimes(value);
  }
  return j;
}

nlohmann::json resultFile(const fs::path& path) {
  return withoutWallTimes(nlohmann::json::parse(readFile(path)));
}

// Runs the tiny reproduction into `out`, stopping it as `stage_marker`'s stage
// begins (empty: never); returns the error of a stopped run ("" when it ran through).
std::string reproduceUntil(const fs::path& out, const std::string& stage_marker, bool resume,
                           std::string* log = nullptr) {
  std::atomic<bool> stop{false};
  StopAtStage buffer(stop, stage_marker);
  std::ostream stream(&buffer);
  ReproduceOptions options = tinyOptions(out);
  options.log = &stream;
  options.stop = &stop;
  options.resume = resume;
  std::string error;
  try {
    (void)reproducePaper(options);
  } catch (const InputError& e) {
    error = e.what();
  }
  if (log != nullptr) *log = buffer.logged;
  return error;
}

TEST_F(Reproduction, AStoppedRunResumesStageByStageToTheResultOfOneThatRanThrough) {
  const fs::path through = dir_ / "through", stopped = dir_ / "stopped";
  ASSERT_EQ(reproduceUntil(through, "", false), "");

  // Stopped as the rocky scenario begins: the collections and Fig. 7 are done.
  EXPECT_NE(reproduceUntil(stopped, "== the rocky scenario", false).find("interrupted"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(stopped / "fig7.journal"));
  EXPECT_FALSE(fs::exists(stopped / "report.md"));
  // Without --resume the stopped run is refused, naming its journal.
  const std::string refused = reproduceUntil(stopped, "", false);
  EXPECT_NE(refused.find("--resume"), std::string::npos) << refused;
  EXPECT_NE(refused.find("fig7.journal"), std::string::npos) << refused;

  // Resumed, and stopped again as the benchmark begins: the rocky scenario is done.
  std::string log;
  EXPECT_NE(reproduceUntil(stopped, "== the terrain-family benchmark", true, &log).find("stopped"),
            std::string::npos)
      << log;
  EXPECT_TRUE(fs::exists(stopped / "rocky" / "rocky.journal"));
  EXPECT_EQ(log.find("rocky: both runs kept"), std::string::npos) << log;

  // Resumed to the end: the rocky runs come from their journal, not walked again.
  ASSERT_EQ(reproduceUntil(stopped, "", true, &log), "");
  EXPECT_NE(log.find("rocky: both runs kept"), std::string::npos) << log;
  for (const char* file :
       {"fig7.json", "rocky/rocky.json", "gauntlet/gauntlet.json", "report.json"}) {
    EXPECT_EQ(resultFile(stopped / file), resultFile(through / file)) << file;
  }
  EXPECT_EQ(readFile(stopped / "fig7.csv"), readFile(through / "fig7.csv"));
  EXPECT_EQ(readFile(stopped / "rocky" / "learned" / "stances.csv"),
            readFile(through / "rocky" / "learned" / "stances.csv"));
  for (const fs::path& journal : reproductionJournals(stopped))
    EXPECT_FALSE(fs::exists(journal)) << journal;
}

}  // namespace
}  // namespace foothold
