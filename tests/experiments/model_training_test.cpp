// The training pipeline's choice by walking: every ridge penalty of the
// cross-validated basis walks with every k, and the pair that walks best is
// the model written.
#include "foothold/experiments/model_training.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/harness/sample_files.hpp"
#include "foothold/learning/sample_set.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

using test_support::ScratchDirectory;

SlipModelOptions hinge(double lambda) {
  SlipModelOptions o;
  o.basis = SlipBasisKind::kHinge;
  o.knots = 2;
  o.ridge_lambda = lambda;
  return o;
}

// A test-sized training into `dir`: four family trials, one walk per family
// and candidate, two folds.
ModelTrainingOptions tinyTraining(const ScratchDirectory& dir, std::ostringstream& log) {
  ModelTrainingOptions o;
  o.out = dir.path() / "model.json";
  o.sources = {CollectionStrategy::kFamilies};
  o.family_trials = 4;
  o.k_walks = 1;
  o.validation.folds = 2;
  o.jobs = 2;
  o.log = &log;
  return o;
}

TEST(ModelTraining, WalksEveryPenaltyOfTheChosenBasisWithEveryK) {
  const ScratchDirectory dir;
  std::ostringstream log;
  ModelTrainingOptions o = tinyTraining(dir, log);
  o.grid = {hinge(0.1), hinge(1.0)};
  o.k_candidates = {4.0, 8.0};
  const ModelTrainingResult r = trainSlipModel(o);
  EXPECT_EQ(r.models_walked, 2U) << log.str();
  ASSERT_TRUE(r.step_shared_slip.has_value());
  EXPECT_GT(r.step_shared_slip->groups, 0U);
  EXPECT_NE(log.str().find("the feet of one step share"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("walking 4 candidates"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("model 2: hinge, 2 knots, lambda "), std::string::npos) << log.str();
  // The file is one of the two fits, with its own validation and the k it walked best with.
  const SlipModel written = loadSlipModel(o.out);
  const double lambda = written.options().ridge_lambda;
  EXPECT_TRUE(lambda == 0.1 || lambda == 1.0) << lambda;
  ASSERT_TRUE(r.search.has_value());
  const auto it =
      std::find_if(r.search->candidates.begin(), r.search->candidates.end(),
                   [&](const SlipModelCandidate& c) { return c.options.ridge_lambda == lambda; });
  ASSERT_NE(it, r.search->candidates.end());
  ASSERT_TRUE(written.validation().has_value());
  EXPECT_EQ(written.validation()->quality.r2, it->quality.r2);
  ASSERT_TRUE(written.selection().has_value());
  EXPECT_EQ(written.selection()->scores.size(), 2U);
  EXPECT_EQ(written.selection()->walks, 10U);

  // Without walking the penalties, only the r² choice walks.
  o.walk_penalties = false;
  log.str("");
  const ModelTrainingResult alone = trainSlipModel(o);
  EXPECT_EQ(alone.models_walked, 1U) << log.str();
  EXPECT_EQ(loadSlipModel(o.out).options().ridge_lambda,
            alone.search->chosen().options.ridge_lambda);
}

TEST(ModelTraining, CollectsAndWalksOnlyTheFamiliesGiven) {
  const ScratchDirectory dir;
  std::ostringstream log;
  ModelTrainingOptions o = tinyTraining(dir, log);
  o.families = {TerrainFamily::kPits, TerrainFamily::kStairs};
  o.model = hinge(1.0);
  o.k_candidates = {8.0};
  const ModelTrainingResult r = trainSlipModel(o);
  EXPECT_EQ(r.groups, 4U) << log.str();
  const SampleSet samples = loadSampleSet(dir.path() / "model.data" / "samples-families.csv", {});
  const auto family = std::find(samples.label_names.begin(), samples.label_names.end(), "family");
  ASSERT_NE(family, samples.label_names.end());
  const auto column = static_cast<std::size_t>(family - samples.label_names.begin());
  ASSERT_GT(samples.size(), 0U);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const std::string& name = samples.labels[s * samples.label_names.size() + column];
    EXPECT_TRUE(name == "pits" || name == "stairs") << name;
  }
  // One walk per family given, and only those.
  ASSERT_TRUE(loadSlipModel(o.out).selection().has_value());
  EXPECT_EQ(loadSlipModel(o.out).selection()->walks, 2U);
  EXPECT_NE(log.str().find("2 walks each (1 per family)"), std::string::npos) << log.str();

  o.families = {TerrainFamily::kPits, TerrainFamily::kPits};
  EXPECT_THROW((void)trainSlipModel(o), InputError);
  o.families = {TerrainFamily::kPits};
  o.sources = {CollectionStrategy::kFamilies, CollectionStrategy::kFamilies};
  EXPECT_THROW((void)trainSlipModel(o), InputError);
  o.sources = {CollectionStrategy::kFamilies};
  o.families.clear();
  EXPECT_THROW((void)trainSlipModel(o), InputError);
}

// With a gait given, the collection is described by its name, so that one
// walked with the built-in gait is not reused for it, and its walks and the
// k walks slip otherwise.
TEST(ModelTraining, CollectsAndWalksWithTheGaitGiven) {
  const ScratchDirectory dir;
  const auto train = [&dir](std::optional<GaitParams> gait) {
    std::ostringstream log;
    ModelTrainingOptions o = tinyTraining(dir, log);
    o.families = {TerrainFamily::kStairs};
    o.family_trials = 2;
    o.model = hinge(1.0);
    o.k_candidates = {8.0};
    o.gait = gait;
    if (gait) o.gait_name = "steps";
    (void)trainSlipModel(o);
    return loadSlipModel(o.out);
  };
  const auto gaitOfCollection = [&dir] {
    const SampleFileInfo info =
        readSampleSidecar(dir.path() / "model.data" / "samples-families.csv");
    return nlohmann::json::parse(info.protocol).at("gait").get<std::string>();
  };
  const SlipModel level = train(std::nullopt);
  EXPECT_EQ(gaitOfCollection(), "built-in");
  GaitParams steps;
  steps.pitch_follows_footholds = 1.0;
  steps.pitch_steps_only = true;
  const SlipModel pitched = train(steps);  // the same work directory
  EXPECT_EQ(gaitOfCollection(), "steps");
  ASSERT_TRUE(level.selection().has_value());
  ASSERT_TRUE(pitched.selection().has_value());
  EXPECT_NE(level.selection()->scores.front(), pitched.selection()->scores.front());
}

// Inputs no selector can give, and repeated k candidates, fail before any
// walk: no sample file is started.
TEST(ModelTraining, RefusesBadInputsAndCandidatesBeforeCollecting) {
  const ScratchDirectory dir;
  std::ostringstream log;
  ModelTrainingOptions o = tinyTraining(dir, log);
  const auto refused = [&](const std::string& fragment) {
    try {
      (void)trainSlipModel(o);
      ADD_FAILURE() << "accepted; expected an error with '" << fragment << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "model.data" / "samples-families.csv"));
  };
  o.inputs = {"K3", "height"};
  refused("model input 'height' is neither a terrain descriptor nor K1..K4");
  o.inputs = {"K4", "drop_r15mm", "K4"};
  refused("model input 'K4' given twice");
  o.inputs.clear();
  refused("no model input");
  o.inputs = {"K4", "drop_r15mm"};
  o.k_candidates = {1.0, 2.0, 1.0};
  refused("k candidate 1 given twice");
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

// The step groups of stepSharedSlip: stances 3s..3s+2 of one trial, checked
// against the shared variance of the same slips grouped by hand.
TEST(StepSharedSlip, GroupsTheStancesOfEachStepOfEachWalk) {
  const ScratchDirectory dir;
  const std::filesystem::path walks = dir.path() / "walks.csv";
  writeText(walks,
            "K1,K2,K3,K4,slip,trial,leg,stance\n"
            "0,0,0,0,0.10,0,RF,6\n0,0,0,0,0.12,0,LM,7\n0,0,0,0,0.11,0,RR,8\n"
            "0,0,0,0,0.40,0,LF,9\n0,0,0,0,0.30,0,LR,11\n"
            "0,0,0,0,0.05,1,RF,6\n0,0,0,0,0.07,1,LM,7\n0,0,0,0,0.02,1,RR,8\n"
            "0,0,0,0,0.90,1,LF,9\n");
  const std::filesystem::path primitives = dir.path() / "primitives.csv";
  writeText(primitives, "K1,K2,K3,K4,slip,trial,leg\n0,0,0,0,0.5,0,RF\n0,0,0,0,0.6,0,LM\n");
  const std::optional<SharedVariance> shared = stepSharedSlip({walks, primitives});
  ASSERT_TRUE(shared.has_value());
  const std::vector<double> slips{0.10, 0.12, 0.11, 0.40, 0.30, 0.05, 0.07, 0.02, 0.90};
  const std::vector<std::size_t> steps{0, 0, 0, 1, 1, 2, 2, 2, 3};
  const SharedVariance expected = sharedVariance(slips, steps);
  EXPECT_EQ(shared->groups, 3U);  // the last step has one stance
  EXPECT_EQ(shared->samples, 8U);
  EXPECT_EQ(shared->intraclass_correlation, expected.intraclass_correlation);
  EXPECT_EQ(shared->others_correlation, expected.others_correlation);
  EXPECT_TRUE(std::isfinite(shared->intraclass_correlation));

  // A file without stance indices has no steps.
  EXPECT_FALSE(stepSharedSlip({primitives}).has_value());
  // Stances of both tripods in one step: not a tripod gait's numbering.
  const std::filesystem::path mixed = dir.path() / "mixed.csv";
  writeText(mixed, "K1,K2,K3,K4,slip,trial,leg,stance\n0,0,0,0,0.1,0,RF,6\n0,0,0,0,0.2,0,LF,7\n");
  EXPECT_FALSE(stepSharedSlip({mixed}).has_value());
  const std::filesystem::path bad = dir.path() / "bad.csv";
  writeText(bad, "K1,K2,K3,K4,slip,trial,leg,stance\n0,0,0,0,0.1,0,RF,6x\n");
  EXPECT_THROW((void)stepSharedSlip({bad}), InputError);
  writeText(bad, "K1,K2,K3,K4,slip,trial,leg,stance\n0,0,0,0,0.1,0,XX,6\n");
  EXPECT_THROW((void)stepSharedSlip({bad}), InputError);
}

}  // namespace
}  // namespace foothold
