// The shipped model (models/learned.json): it loads, carries its validation
// and the command that trained it, and is what `--planner learned` selects.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "foothold/core/error.hpp"
#include "foothold/experiments/model_training.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/selection/slip_model_planner.hpp"

namespace foothold {
namespace {

const std::filesystem::path kShipped =
    std::filesystem::path(FOOTHOLD_SOURCE_DIR) / "models" / "learned.json";

TEST(ShippedModel, LoadsWithItsValidationAndProvenance) {
  ASSERT_TRUE(std::filesystem::exists(kShipped)) << kShipped;
  EXPECT_EQ(modelFileKind(kShipped), kSlipModelKind);
  const SlipModel model = loadSlipModel(kShipped);
  ASSERT_TRUE(model.validation().has_value());
  const SlipModelValidation& v = *model.validation();
  EXPECT_GE(v.folds, 2);
  EXPECT_GT(v.quality.n, 1000U);
  EXPECT_TRUE(std::isfinite(v.quality.r2));
  EXPECT_TRUE(std::isfinite(v.quality.rmse));
  EXPECT_TRUE(std::isfinite(v.quality.spearman));
  EXPECT_EQ(model.provenance().command.rfind("foothold train --out models/learned.json", 0), 0U)
      << model.provenance().command;
  EXPECT_EQ(model.provenance().data_digest.rfind("fnv1a64:", 0), 0U);
  EXPECT_EQ(model.inputNames(), defaultModelInputs());
  // Every input is one the selector computes.
  EXPECT_NO_THROW(SlipModelPlanner(std::make_shared<const SlipModel>(model)));
  // k was chosen by walking, among the documented candidates.
  ASSERT_TRUE(model.selection().has_value());
  const SlipModelSelection& s = *model.selection();
  EXPECT_EQ(s.candidates, ModelTrainingOptions{}.k_candidates);
  EXPECT_EQ(s.walks, 50U);
  const auto best = std::min_element(s.scores.begin(), s.scores.end()) - s.scores.begin();
  EXPECT_EQ(s.k, s.candidates[static_cast<std::size_t>(best)]);
}

TEST(ShippedModel, IsThePlannerNamedLearned) {
  ::unsetenv("FOOTHOLD_MODEL");
  EXPECT_EQ(defaultLearnedModelPath(), kShipped);
  const PlannerSpec spec = parsePlannerSpec("learned");
  EXPECT_EQ(spec.kind, PlannerSpec::Kind::kLearned);
  ASSERT_TRUE(spec.model);
  ASSERT_TRUE(spec.model->selection().has_value());
  EXPECT_EQ(spec.selector.k, spec.model->selection()->k);  // the model's k, not the default
  ::setenv("FOOTHOLD_MODEL", "/nonexistent/model.json", 1);
  EXPECT_THROW((void)parsePlannerSpec("learned"), InputError);
  ::unsetenv("FOOTHOLD_MODEL");
}

}  // namespace
}  // namespace foothold
