// The Fig. 7 machinery: learning the surfaces, the conditions, the walks and
// their statistics, the result files.
#include "foothold/experiments/fig7_evaluation.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "foothold/core/error.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using testing_support::readFile;
using testing_support::ScratchDirectory;

// Samples with slip = 0.05 + 2·K2 + 0.1·(K3 − 3)² on a spread of coefficients.
SampleSet syntheticSamples(std::size_t n) {
  SampleSet set;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> k1(-0.02, 0.02), k2(0.0, 0.05), k3(2.6, 3.14);
  for (std::size_t i = 0; i < n; ++i) {
    Sample s;
    s.k = {k1(rng), k2(rng), k3(rng), 0.0};
    s.slip = 0.05 + 2.0 * s.k.k2 + 0.1 * (s.k.k3 - 3.0) * (s.k.k3 - 3.0);
    set.samples.push_back(s);
  }
  return set;
}

TEST(Fig7Learning, LearnsTheFourVariantsOrSaysWhyNot) {
  const std::vector<SurfaceVariant> variants = paperSurfaceVariants();
  ASSERT_EQ(variants.size(), 4u);
  EXPECT_EQ(variants[0].name, "random-K1K2");
  EXPECT_EQ(variants[3].name, "primitives-K1K2K3");
  EXPECT_EQ(variants[3].inputs.size(), 3u);

  const SampleSet samples = syntheticSamples(3000);
  const LearnedSurface k1k2 = learnSurface(variants[0], samples);
  ASSERT_TRUE(k1k2.surface) << k1k2.error;
  EXPECT_EQ(k1k2.samples, 3000u);
  // The trend in K2 is learned (bin means at 10 bins, degree 3).
  const double low = k1k2.surface->evaluate(TerrainCoefficients{0.0, 0.005, 3.0, 0.0});
  const double high = k1k2.surface->evaluate(TerrainCoefficients{0.0, 0.045, 3.0, 0.0});
  EXPECT_NEAR(high - low, 2.0 * 0.04, 0.01);

  // Too few samples for a cubic in three inputs: an error, not a throw.
  const LearnedSurface starved = learnSurface(variants[1], syntheticSamples(5));
  EXPECT_FALSE(starved.surface);
  EXPECT_FALSE(starved.error.empty());
}

// The same samples in trials of 20 stances (a `trial` column, as collect writes).
SampleSet syntheticTrials(std::size_t n) {
  SampleSet set = syntheticSamples(n);
  set.label_names = {"trial"};
  for (std::size_t i = 0; i < n; ++i)
    set.labels.push_back(std::to_string(i / 20));
  return set;
}

TEST(Fig7Learning, ValidatesEachSurfaceOnHeldOutTrials) {
  const SurfaceVariant k1k2k3 = paperSurfaceVariants()[1];
  const LearnedSurface learned = learnSurface(k1k2k3, syntheticTrials(3000));
  ASSERT_TRUE(learned.surface) << learned.error;
  ASSERT_TRUE(learned.surface->validation().has_value()) << learned.validation_error;
  const SurfaceValidation& v = *learned.surface->validation();
  EXPECT_EQ(v.folds, 5);
  EXPECT_EQ(v.group_by, "trial");
  EXPECT_EQ(v.n, 3000u);
  // The slip is a noise-free quadratic in K2 and K3: held out, the binned
  // cubic still predicts most of its variance.
  EXPECT_GT(v.r2, 0.8);
  EXPECT_GT(v.spearman, 0.8);

  // Without trials the surface is still learned, and says why it has no validation.
  const LearnedSurface unlabelled = learnSurface(k1k2k3, syntheticSamples(3000));
  ASSERT_TRUE(unlabelled.surface);
  EXPECT_FALSE(unlabelled.surface->validation().has_value());
  EXPECT_NE(unlabelled.validation_error.find("trial"), std::string::npos)
      << unlabelled.validation_error;
}

TEST(Fig7Conditions, ComeInThePapersOrderWithUnavailableSurfacesMarked) {
  std::vector<LearnedSurface> surfaces;
  for (const SurfaceVariant& v : paperSurfaceVariants()) {
    LearnedSurface s;
    s.variant = v;
    s.error = "too few bins";
    surfaces.push_back(s);
  }
  surfaces[2] = learnSurface(paperSurfaceVariants()[2], syntheticSamples(2000));
  const std::vector<EvaluationCondition> c = fig7Conditions(surfaces, EvaluationProtocol{});
  const std::vector<std::string> names{
      "flat",        "nominal",       "random",          "heuristic",
      "random-K1K2", "random-K1K2K3", "primitives-K1K2", "primitives-K1K2K3"};
  ASSERT_EQ(c.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(c[i].name, names[i]);
  EXPECT_TRUE(c[0].flat_terrain);
  EXPECT_FALSE(c[1].flat_terrain);
  EXPECT_EQ(c[4].unavailable, "not learned: too few bins");
  EXPECT_TRUE(c[6].unavailable.empty());
  EXPECT_EQ(c[6].planner.kind, PlannerSpec::Kind::kLearned);
  EXPECT_EQ(c[6].planner.selector.k, 8.0);
}

class Fig7Evaluation : public ScratchDirectory {};

// Two runs of 8 cm on 1 m terrains: walks of a second or two.
EvaluationProtocol shortProtocol() {
  EvaluationProtocol protocol;
  protocol.runs = 2;
  protocol.distance = 0.08;
  protocol.terrain_size = {1.0, 1.0};
  return protocol;
}

TEST_F(Fig7Evaluation, WalksEveryConditionOnTheSameTerrainsAndWritesTheTable) {
  std::vector<LearnedSurface> surfaces{
      learnSurface(paperSurfaceVariants()[2], syntheticSamples(2000))};
  const EvaluationProtocol protocol = shortProtocol();
  std::vector<EvaluationCondition> conditions = fig7Conditions(surfaces, protocol);
  conditions.erase(conditions.begin() + 2, conditions.begin() + 4);  // keep the walks few
  EvaluationCondition missing;
  missing.name = "missing";
  missing.unavailable = "not learned: no data";
  conditions.push_back(missing);

  const EvaluationResult one = runEvaluation(conditions, protocol, 1);
  const EvaluationResult two = runEvaluation(conditions, protocol, 2);
  // A raised stop (a signal) interrupts it: no partial result.
  const std::atomic<bool> stop{true};
  EXPECT_THROW((void)runEvaluation(conditions, protocol, 2, {}, &stop), InputError);
  ASSERT_EQ(one.conditions.size(), 4u);
  for (std::size_t c = 0; c < 3; ++c) {
    const ConditionSummary& s = one.conditions[c];
    ASSERT_EQ(s.runs, 2) << s.name;
    ASSERT_EQ(s.per_run.size(), 2u);
    // Bit-identical whatever the jobs.
    EXPECT_EQ(s.mean_total_slip, two.conditions[c].mean_total_slip) << s.name;
    const double a = s.per_run[0].total_slip, b = s.per_run[1].total_slip;
    EXPECT_DOUBLE_EQ(s.mean_total_slip, 0.5 * (a + b));
    EXPECT_NEAR(s.std_total_slip, std::abs(a - b) / std::sqrt(2.0), 1e-12);
    EXPECT_GT(s.per_run[0].slip_samples, 0);
    EXPECT_EQ(s.falls, 0);
  }
  // The same terrain and walk seeds in every rough condition; flat ground for "flat".
  EXPECT_EQ(one.conditions[0].per_run[1].terrain_seed, 0u);
  EXPECT_EQ(one.conditions[1].per_run[1].terrain_seed, one.conditions[2].per_run[1].terrain_seed);
  EXPECT_NE(one.conditions[1].per_run[0].terrain_seed, one.conditions[1].per_run[1].terrain_seed);
  EXPECT_EQ(one.conditions[0].per_run[1].walk_seed, one.conditions[2].per_run[1].walk_seed);
  EXPECT_EQ(one.conditions[3].runs, 0);
  EXPECT_TRUE(std::isnan(one.conditions[3].mean_total_slip));

  writeEvaluation(one, dir_);
  const std::string csv = readFile(dir_ / "fig7.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "condition,runs,mean_total_slip,std_total_slip,mean_slip,falls,steps_not_achievable");
  EXPECT_NE(csv.find("\nflat,2,"), std::string::npos);
  EXPECT_NE(csv.find("\nprimitives-K1K2,2,"), std::string::npos);
  EXPECT_NE(csv.find("\nmissing,0,nan,nan,nan,0,0\n"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(readFile(dir_ / "fig7.json"));
  EXPECT_EQ(j.at("conditions").size(), 4u);
  EXPECT_EQ(j.at("conditions")[1].at("per_run").size(), 2u);
  EXPECT_EQ(j.at("conditions")[3].at("unavailable"), "not learned: no data");
  EXPECT_EQ(j.at("protocol").at("runs"), 2);
}

TEST_F(Fig7Evaluation, AStoppedEvaluationResumesFromItsJournalToTheSameResult) {
  std::vector<LearnedSurface> surfaces{
      learnSurface(paperSurfaceVariants()[2], syntheticSamples(2000))};
  const EvaluationProtocol protocol = shortProtocol();
  std::vector<EvaluationCondition> conditions = fig7Conditions(surfaces, protocol);
  conditions.erase(conditions.begin(), conditions.begin() + 4);  // the learned one only
  const EvaluationResult reference = runEvaluation(conditions, protocol, 1);

  const EvaluationJournal journal{dir_ / "fig7.journal", true};
  std::atomic<bool> stop{false};
  EXPECT_THROW((void)runEvaluation(
                   conditions, protocol, 1, [&stop](std::size_t, std::size_t) { stop = true; },
                   &stop, journal),
               InputError);
  std::istringstream lines(readFile(journal.path));
  std::string identity, first, second;
  std::getline(lines, identity);
  ASSERT_TRUE(std::getline(lines, first));
  EXPECT_FALSE(std::getline(lines, second));  // one walk journaled, the stopped one not
  const nlohmann::json record = nlohmann::json::parse(first);

  // Without resuming, a journal is refused; with another protocol, too.
  EXPECT_THROW((void)runEvaluation(conditions, protocol, 1, {}, nullptr, {journal.path, false}),
               InputError);
  EvaluationProtocol other = protocol;
  other.distance = 0.09;
  EXPECT_THROW((void)runEvaluation(conditions, other, 1, {}, nullptr, journal), InputError);

  std::vector<std::size_t> reported;
  const EvaluationResult resumed = runEvaluation(
      conditions, protocol, 2,
      [&reported](std::size_t done, std::size_t) { reported.push_back(done); }, nullptr, journal);
  EXPECT_EQ(reported, (std::vector<std::size_t>{1, 2}));
  const auto item = record.at("item").get<std::size_t>();
  EXPECT_EQ(resumed.conditions[0].per_run[item].wall_time,
            record.at("record").at("wall_time").get<double>());  // kept, not walked again
  EXPECT_EQ(resumed.conditions[0].mean_total_slip, reference.conditions[0].mean_total_slip);
  for (std::size_t r = 0; r < 2; ++r) {
    const EvaluationRun& a = reference.conditions[0].per_run[r];
    const EvaluationRun& b = resumed.conditions[0].per_run[r];
    EXPECT_EQ(a.total_slip, b.total_slip);
    EXPECT_EQ(a.mean_slip, b.mean_slip);
    EXPECT_EQ(a.slip_samples, b.slip_samples);
    EXPECT_EQ(a.heading_error, b.heading_error);
    EXPECT_EQ(a.max_orientation_error, b.max_orientation_error);
    EXPECT_EQ(a.distance, b.distance);
    EXPECT_EQ(a.terrain_seed, b.terrain_seed);
  }
}

TEST(Fig7EvaluationProtocol, RefusesBadValues) {
  EvaluationProtocol p;
  p.runs = 0;
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.distance = 2.0;
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.selector.k = -1.0;
  EXPECT_THROW(p.validate(), InputError);
}

}  // namespace
}  // namespace foothold
