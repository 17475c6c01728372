// The pipeline's collection step: a complete file of the same protocol is
// reused, anything else is collected afresh.
#include "foothold/experiments/fig7_pipeline.hpp"

#include <gtest/gtest.h>

#include "foothold/core/error.hpp"
#include "foothold/harness/sample_files.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;
using testing_support::readFile;
using testing_support::ScratchDirectory;
using testing_support::smallPrimitiveProtocol;
using testing_support::smallRandomProtocol;

class Fig7Pipeline : public ScratchDirectory {};

TEST_F(Fig7Pipeline, ReusesACompleteCollectionOfTheSameProtocolOnly) {
  CollectionProtocol protocol = smallRandomProtocol(1);
  protocol.random.distance = 0.08;
  const fs::path path = dir_ / "samples-random.csv";
  EXPECT_GT(collectOrReuse(protocol, path, 1, nullptr, nullptr), 0.0);
  const std::string first = readFile(path);
  EXPECT_EQ(collectOrReuse(protocol, path, 1, nullptr, nullptr), 0.0);  // reused
  EXPECT_EQ(readFile(path), first);

  protocol.seed += 1;  // another experiment: collected again, replacing the file
  EXPECT_GT(collectOrReuse(protocol, path, 1, nullptr, nullptr), 0.0);
  EXPECT_NE(readFile(path), first);
  EXPECT_EQ(readSampleSidecar(path).protocol, protocolDescription(protocol));
}

TEST_F(Fig7Pipeline, WalksExtraConditionsOnTheSameRunsAndRefusesATakenName) {
  Fig7PipelineOptions o;
  o.out = dir_ / "out";
  o.random_protocol = smallRandomProtocol(1, 2);
  o.random_protocol.random.distance = 0.08;
  o.random_protocol.random.terrain_size = {1.0, 1.0};
  o.primitive_protocol = smallPrimitiveProtocol(PrimitiveKind::kHill, 0.03, 0.0, 2);
  o.primitive_protocol.primitives.heights = {0.0, 0.03};
  o.learning.fit.degree = 1;
  o.evaluation.runs = 1;
  o.evaluation.distance = 0.08;
  o.evaluation.terrain_size = {1.0, 1.0};
  o.jobs = 2;
  EvaluationCondition extra;
  extra.name = "heuristic-again";
  extra.planner.kind = PlannerSpec::Kind::kHeuristic;
  o.extra_conditions = {extra};
  const Fig7PipelineResult r = runFig7Pipeline(o);
  ASSERT_FALSE(r.evaluation.conditions.empty());
  EXPECT_EQ(r.evaluation.conditions.back().name, "heuristic-again");
  const ConditionSummary* again = r.evaluation.find("heuristic-again");
  const ConditionSummary* heuristic = r.evaluation.find("heuristic");
  ASSERT_NE(again, nullptr);
  ASSERT_NE(heuristic, nullptr);
  EXPECT_EQ(again->runs, 1);
  // The same planner on the same terrain with the same walk seed: the same walk.
  EXPECT_EQ(again->mean_total_slip, heuristic->mean_total_slip);
  EXPECT_NE(readFile(o.out / "fig7.csv").find("heuristic-again,"), std::string::npos);

  o.extra_conditions[0].name = "random";
  try {
    (void)runFig7Pipeline(o);
    ADD_FAILURE() << "a condition named like one of the paper's was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'random'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace foothold
