// Grouped cross-validation of slip models and the search of their options.
#include "foothold/learning/slip_model_search.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::errorOf;
using testing::makeTrialSamples;
using testing::ScaledPolynomial;

// slip = 0.30 + 0.10 u1 + 0.20 u2 + 0.04 u1² − 0.03 u1 u2 + 0.06 u2² in the
// scaled K1, K2 of the synthetic box.
ScaledPolynomial quadraticInK1K2() {
  return {{CoefficientId::kK1, CoefficientId::kK2},
          PolynomialBasis(2, 2),
          {0.30, 0.10, 0.20, 0.04, -0.03, 0.06},
          {}};
}

ScaledPolynomial linearInK1K2() {
  return {{CoefficientId::kK1, CoefficientId::kK2}, PolynomialBasis(2, 1), {0.30, 0.10, 0.20}, {}};
}

SlipModelOptions polynomial(int degree, double lambda) {
  SlipModelOptions o;
  o.basis = SlipBasisKind::kPolynomial;
  o.degree = degree;
  o.ridge_lambda = lambda;
  return o;
}

SlipModelOptions hinge(int knots, double lambda) {
  SlipModelOptions o;
  o.basis = SlipBasisKind::kHinge;
  o.knots = knots;
  o.ridge_lambda = lambda;
  return o;
}

// Trial samples with a descriptive column "height" (K2 in cm) that is "nan"
// on every 7th row, so dataset rows and sample rows differ.
SampleSet samplesWithHeight(int trials, int per_trial, double noise) {
  SampleSet set = makeTrialSamples(trials, per_trial, noise, quadraticInK1K2());
  SampleSet out;
  out.samples = set.samples;
  out.label_names = {"trial", "leg", "height"};
  for (std::size_t s = 0; s < set.size(); ++s) {
    out.labels.push_back(set.labels[2 * s]);
    out.labels.push_back(set.labels[2 * s + 1]);
    out.labels.push_back(s % 7 == 3 ? "nan" : formatNumber(100.0 * set.samples[s].k.k2));
  }
  return out;
}

TEST(SlipModelCrossValidation, HeldOutRowsArePredictedByTheOtherFoldsAlone) {
  const SampleSet samples = samplesWithHeight(20, 30, 0.01);
  const SlipDataset data = slipDatasetFromSamples(samples, {"K1", "height"});
  ASSERT_GT(data.dropped_non_finite, 0U);
  const CrossValidationOptions cv{.folds = 5, .group_by = "trial", .seed = 3};
  const SlipModelOptions options = hinge(4, 0.01);
  const SlipModelCrossValidation result = crossValidateSlipModel(samples, data, options, cv);
  EXPECT_EQ(result.groups, 20U);
  EXPECT_EQ(result.options.seed, 3U);
  ASSERT_EQ(result.predictions.size(), data.rows());

  // The same by hand: the folds of the samples, through source_rows.
  const FoldAssignment folds = assignFolds(samples, cv);
  const auto trial = [&](std::size_t s) { return samples.labels[s * 3]; };
  for (int f = 0; f < 5; ++f) {
    SlipDataset training;
    training.input_names = data.input_names;
    std::set<std::string> training_trials;
    for (std::size_t r = 0; r < data.rows(); ++r) {
      if (folds.fold[data.source_rows[r]] == f) continue;
      training.inputs.insert(training.inputs.end(), data.row(r).begin(), data.row(r).end());
      training.slip.push_back(data.slip[r]);
      training.source_rows.push_back(data.source_rows[r]);
      training_trials.insert(trial(data.source_rows[r]));
    }
    const SlipModel model = SlipModel::fit(training, options);
    std::size_t held_out = 0;
    for (std::size_t r = 0; r < data.rows(); ++r) {
      if (folds.fold[data.source_rows[r]] != f) continue;
      ++held_out;
      // Never from a trial the fold trained on …
      EXPECT_EQ(training_trials.count(trial(data.source_rows[r])), 0U) << r;
      // … and exactly the prediction of the model of the other folds.
      ASSERT_TRUE(std::isfinite(result.predictions[r]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(result.predictions[r]),
                std::bit_cast<std::uint64_t>(model.predict(data.row(r))))
          << "fold " << f << " row " << r;
    }
    EXPECT_GT(held_out, 0U);
  }
  const PredictionQuality q = predictionQuality(result.predictions, data.slip);
  EXPECT_EQ(result.quality.n, data.rows());
  EXPECT_EQ(result.quality.rmse, q.rmse);
  EXPECT_EQ(result.quality.r2, q.r2);
  EXPECT_GT(result.quality.r2, 0.9);
  EXPECT_GT(result.basis_size, 2U);
}

TEST(SlipModelCrossValidation, AFailingFoldIsNamed) {
  // 5 trials of 2 samples: each fold trains on 8 rows, too few for a cubic in two inputs.
  const SampleSet samples = makeTrialSamples(5, 2, 0.01, quadraticInK1K2());
  const SlipDataset data = slipDatasetFromSamples(samples, {"K1", "K2"});
  const std::string message = errorOf(
      [&] { (void)crossValidateSlipModel(samples, data, polynomial(3, 0.01), {.folds = 5}); });
  EXPECT_NE(message.find("fold 1 of 5"), std::string::npos) << message;
  EXPECT_NE(message.find("too few samples for polynomial degree 3, lambda 0.01: need at least 11, "
                         "have 8"),
            std::string::npos)
      << message;
}

TEST(SlipModelCrossValidation, RefusesADatasetOfOtherSamples) {
  const SampleSet samples = makeTrialSamples(10, 10, 0.01, quadraticInK1K2());
  SlipDataset data = slipDatasetFromSamples(samples, {"K1", "K2"});
  data.source_rows[4] = samples.size();
  EXPECT_THROW((void)crossValidateSlipModel(samples, data, hinge(4, 0.01)), InputError);
  data = slipDatasetFromSamples(samples, {"K1", "K2"});
  data.source_rows.pop_back();
  EXPECT_THROW((void)crossValidateSlipModel(samples, data, hinge(4, 0.01)), InputError);
  data = slipDatasetFromSamples(samples, {"K1", "K2"});
  EXPECT_THROW((void)crossValidateSlipModel(samples, data, hinge(4, 0.01), {.group_by = "run"}),
               InputError);
  EXPECT_THROW((void)crossValidateSlipModel(samples, data, hinge(0, 0.01)), InputError);
}

TEST(SlipModelSearch, DefaultGridIsTheDocumentedOne) {
  const std::vector<SlipModelOptions> grid = defaultSlipModelGrid();
  ASSERT_EQ(grid.size(), 25U);
  std::vector<std::string> names;
  for (const SlipModelOptions& o : grid)
    names.push_back(describe(o));
  EXPECT_EQ(names[0], "polynomial degree 1, lambda 0.0001");
  EXPECT_EQ(names[4], "polynomial degree 1, lambda 1");
  EXPECT_EQ(names[7], "polynomial degree 2, lambda 0.01");
  EXPECT_EQ(names[10], "hinge, 4 knots, lambda 0.0001");
  EXPECT_EQ(names[19], "hinge, 8 knots, lambda 1");
  EXPECT_EQ(names[23], "hinge, 4 knots with interactions, lambda 0.1");
  for (const SlipModelOptions& o : grid)
    EXPECT_NE(o.basis, SlipBasisKind::kBoostedTrees);
  std::vector<std::string> trees;
  for (const SlipModelOptions& o : boostedTreesGrid())
    trees.push_back(describe(o));
  ASSERT_EQ(trees.size(), 6U);
  EXPECT_EQ(trees[0], "boosted trees, 200 of depth 3, learning rate 0.05");
  EXPECT_EQ(trees[3], "boosted trees, 400 of depth 4, learning rate 0.05");
  EXPECT_EQ(trees[5], "boosted trees, 400 of depth 6, learning rate 0.05");
  for (const SlipModelOptions& o : grid)
    EXPECT_NO_THROW(o.validate());
}

TEST(SlipModelSearch, PrefersTheDegreeOfAQuadratic) {
  const SampleSet samples = makeTrialSamples(40, 50, 0.01, quadraticInK1K2());
  const SlipDataset data = slipDatasetFromSamples(samples, {"K1", "K2"});
  const CrossValidationOptions cv{.folds = 5, .group_by = "trial", .seed = 1};
  const SlipModelSearch two =
      searchSlipModel(samples, data, {polynomial(1, 1e-4), polynomial(2, 1e-4)}, cv);
  EXPECT_EQ(two.best, 1U);
  EXPECT_GT(two.candidates[1].quality.r2, two.candidates[0].quality.r2 + 0.01);

  const SlipModelSearch search = searchSlipModel(samples, data, defaultSlipModelGrid(), cv);
  ASSERT_EQ(search.candidates.size(), 25U);
  const SlipModelCandidate& best = search.chosen();
  EXPECT_EQ(best.options.basis, SlipBasisKind::kPolynomial) << describe(best.options);
  EXPECT_EQ(best.options.degree, 2) << describe(best.options);
  EXPECT_EQ(best.basis_size, 6U);
  EXPECT_EQ(search.validation.folds, 5);
  EXPECT_EQ(search.validation.group_by, "trial");
  EXPECT_EQ(search.validation.seed, 1U);
  EXPECT_EQ(search.validation.candidates, 25U);
  EXPECT_EQ(search.validation.quality.r2, best.quality.r2);
  EXPECT_EQ(search.validation.quality.n, data.rows());
  EXPECT_NO_THROW(search.validation.validate());
  // Every candidate was validated on the same folds: the one of the search
  // equals a cross-validation of its options alone.
  const SlipModelCrossValidation alone = crossValidateSlipModel(samples, data, best.options, cv);
  EXPECT_EQ(alone.quality.r2, best.quality.r2);
}

TEST(SlipModelSearch, TiesPreferTheSmallerBasisThenTheLargerLambda) {
  // A plane with little noise: every candidate below predicts it equally well.
  const SampleSet samples = makeTrialSamples(20, 40, 1e-4, linearInK1K2());
  const SlipDataset data = slipDatasetFromSamples(samples, {"K1", "K2"});
  const SlipModelSearch search = searchSlipModel(
      samples, data, {polynomial(2, 1e-4), polynomial(1, 1e-4), polynomial(1, 1e-3)}, {.folds = 4});
  for (const SlipModelCandidate& c : search.candidates)
    EXPECT_GT(c.quality.r2, 0.999) << describe(c.options);
  EXPECT_EQ(search.best, 2U) << describe(search.chosen().options);
}

TEST(SlipModelSearch, ChoiceRule) {
  const auto candidate = [](double r2, std::size_t basis, double lambda, bool failed = false) {
    SlipModelCandidate c;
    c.options.ridge_lambda = lambda;
    c.quality.r2 = r2;
    c.basis_size = basis;
    if (failed) c.failure = "fold 1 of 5: too few samples";
    return c;
  };
  // Within 0.001 of the best (0.5005): the smallest basis, then the larger λ.
  const std::vector<SlipModelCandidate> candidates = {
      candidate(0.5, 10, 0.1),   candidate(0.5005, 20, 0.1),   candidate(0.4999, 6, 0.01),
      candidate(0.4999, 6, 0.1), candidate(0.9, 3, 0.1, true), candidate(0.49, 3, 1.0)};
  EXPECT_EQ(chooseSlipModelCandidate(candidates), 3U);
  // An undefined r² is never chosen; nothing qualifying gives nullopt.
  EXPECT_EQ(chooseSlipModelCandidate({candidate(std::nan(""), 3, 1.0), candidate(0.2, 9, 0.1)}),
            1U);
  EXPECT_FALSE(chooseSlipModelCandidate({candidate(0.9, 3, 0.1, true)}).has_value());
  EXPECT_FALSE(chooseSlipModelCandidate({}).has_value());
}

// The finalists that walk: the chosen candidate, then its basis with every
// other λ in grid order; other bases, failed candidates and a repeat of the
// chosen λ are left out.
TEST(SlipModelSearch, FinalistsAreTheChosenBasisWithEveryOtherPenalty) {
  SlipModelSearch search;
  const auto add = [&search](const SlipModelOptions& o, bool failed = false) {
    SlipModelCandidate c;
    c.options = o;
    c.quality.r2 = 0.3;
    if (failed) c.failure = "fold 2 of 5: too few samples";
    search.candidates.push_back(c);
  };
  add(polynomial(1, 0.1));  // 0: another basis
  add(hinge(8, 1e-3));      // 1
  add(hinge(8, 1e-4));      // 2: chosen
  add(hinge(4, 1e-2));      // 3: another knot count
  add(hinge(8, 1e-2), true);
  add(hinge(8, 1.0));   // 5
  add(hinge(8, 1e-4));  // 6: the chosen λ again
  search.best = 2;
  EXPECT_EQ(slipModelFinalists(search), (std::vector<std::size_t>{2, 1, 5}));
  search.best = 0;
  EXPECT_EQ(slipModelFinalists(search), (std::vector<std::size_t>{0}));
  search.candidates.clear();
  EXPECT_TRUE(slipModelFinalists(search).empty());
}

TEST(SlipModelSearch, FailuresAreReportedAndNoValidCandidateIsAnError) {
  const SampleSet samples = makeTrialSamples(5, 3, 0.01, quadraticInK1K2());
  const SlipDataset data = slipDatasetFromSamples(samples, {"K1", "K2"});
  // 12 training rows per fold: enough for a plane (3 basis functions), not for 8 knots per input
  // (19) or 6 (15).
  const SlipModelSearch search =
      searchSlipModel(samples, data, {polynomial(1, 0.01), hinge(8, 0.01)}, {.folds = 5});
  EXPECT_TRUE(search.candidates[0].validated());
  EXPECT_FALSE(search.candidates[1].validated());
  EXPECT_NE(search.candidates[1].failure.find("too few samples"), std::string::npos);
  EXPECT_EQ(search.best, 0U);
  EXPECT_EQ(search.validation.candidates, 2U);

  const std::string message = errorOf([&] {
    (void)searchSlipModel(samples, data, {hinge(8, 0.01), hinge(6, 0.1)}, {.folds = 5});
  });
  EXPECT_NE(message.find("none of the 2 candidates"), std::string::npos) << message;
  EXPECT_NE(message.find("hinge, 8 knots, lambda 0.01: slip model cross-validation fold 1 of 5"),
            std::string::npos)
      << message;
  EXPECT_THROW((void)searchSlipModel(samples, data, {}, {.folds = 5}), InputError);
  EXPECT_NE(errorOf([&] {
              (void)searchSlipModel(samples, data, {polynomial(1, 0.1), polynomial(7, 0.1)},
                                    {.folds = 5});
            }).find("candidate 2"),
            std::string::npos);
}

}  // namespace
}  // namespace foothold
