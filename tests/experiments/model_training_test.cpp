// The training pipeline's choice by walking: every ridge penalty of the
// cross-validated basis walks with every k, and the pair that walks best is
// the model written.
#include "foothold/experiments/model_training.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "foothold/core/error.hpp"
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
  o.families.clear();
  EXPECT_THROW((void)trainSlipModel(o), InputError);
}

}  // namespace
}  // namespace foothold
