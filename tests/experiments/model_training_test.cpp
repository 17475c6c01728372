// The training pipeline's choice by walking: every ridge penalty of the
// cross-validated basis walks with every k, and the pair that walks best is
// the model written.
#include "foothold/experiments/model_training.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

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

TEST(ModelTraining, WalksEveryPenaltyOfTheChosenBasisWithEveryK) {
  const ScratchDirectory dir;
  ModelTrainingOptions o;
  o.out = dir.path() / "model.json";
  o.sources = {CollectionStrategy::kFamilies};
  o.family_trials = 4;
  o.grid = {hinge(0.1), hinge(1.0)};
  o.k_candidates = {4.0, 8.0};
  o.k_walks = 1;
  o.validation.folds = 2;
  o.jobs = 2;
  std::ostringstream log;
  o.log = &log;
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

}  // namespace
}  // namespace foothold
