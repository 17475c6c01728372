// The whole reproduction on a tiny plan: every stage runs, the report holds
// every finding with a verdict and the data behind it.
#include "foothold/experiments/reproduction.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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

TEST_F(Reproduction, RunsEveryStageAndReportsEveryFinding) {
  ReproduceOptions options;
  options.out = dir_ / "out";
  ReproductionPlan& plan = options.plan;
  plan = reproductionPlan(true, 2);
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
  options.plot_script = dir_ / "no-plots";  // the numbers without figures
  options.jobs = 2;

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
  EXPECT_EQ(j.at("gauntlet"), "gauntlet/gauntlet.json");
  EXPECT_NE(md.find("not drawn"), std::string::npos);  // figures missing, said so
  EXPECT_EQ(j.at("plan"), "quick");
}

}  // namespace
}  // namespace foothold
