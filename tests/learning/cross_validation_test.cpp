#include "foothold/learning/cross_validation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "foothold/core/error.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::errorOf;
using testing::makeTrialSamples;
using testing::ScaledPolynomial;

const std::vector<CoefficientId> kK1K2 = {CoefficientId::kK1, CoefficientId::kK2};

// slip = 0.30 + 0.10 u1 + 0.20 u2 + 0.04 u1² − 0.03 u1 u2 + 0.06 u2² in the
// scaled K1, K2 of the synthetic box: Var = 0.0172 for u uniform on [−1, 1]².
ScaledPolynomial quadraticInK1K2() {
  return {kK1K2, PolynomialBasis(2, 2), {0.30, 0.10, 0.20, 0.04, -0.03, 0.06}, {}};
}

// The trial of sample s (the first label column of makeTrialSamples).
const std::string& trialOf(const SampleSet& set, std::size_t s) {
  return set.labels[s * set.label_names.size()];
}

// The same samples with the rows in another order.
SampleSet shuffledRows(const SampleSet& set, std::uint64_t seed) {
  std::vector<std::size_t> order(set.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  SampleSet out;
  out.label_names = set.label_names;
  const std::size_t w = set.label_names.size();
  for (const std::size_t s : order) {
    out.samples.push_back(set.samples[s]);
    for (std::size_t c = 0; c < w; ++c)
      out.labels.push_back(set.labels[s * w + c]);
  }
  return out;
}

std::map<std::string, int> foldOfTrial(const SampleSet& set, const FoldAssignment& a) {
  std::map<std::string, int> out;
  for (std::size_t s = 0; s < set.size(); ++s)
    out.emplace(trialOf(set, s), a.fold[s]);
  return out;
}

TEST(CrossValidation, AKnownPolynomialValidatesToTheNoiseFloor) {
  // 50 trials of 80 stances, slip = quadratic + N(0, σ²), fitted as learn
  // does (10 bins, degree 2). A right model's held-out error is the noise:
  // rmse ≈ σ and r² ≈ 1 − σ²/Var(y), here ≈ 0.63.
  constexpr double kSigma = 0.1;
  const ScaledPolynomial truth = quadraticInK1K2();
  const SampleSet samples = makeTrialSamples(50, 80, kSigma, truth);
  const CrossValidation cv = crossValidate(samples, kK1K2, {10}, {2});
  ASSERT_EQ(cv.quality.n, samples.size());
  EXPECT_EQ(cv.groups, 50u);
  ASSERT_EQ(cv.folds.size(), 5u);

  double mean = 0.0;
  for (const Sample& s : samples.samples)
    mean += s.slip / static_cast<double>(samples.size());
  double sst = 0.0;
  double noise_squares = 0.0;  // the truth's own residuals: the best any surface can do
  for (const Sample& s : samples.samples) {
    sst += (s.slip - mean) * (s.slip - mean);
    noise_squares += (s.slip - truth(s.k)) * (s.slip - truth(s.k));
  }
  const double variance = sst / static_cast<double>(samples.size());
  // The sample rmse of n = 4000 normal residuals has a relative standard
  // deviation of 1/sqrt(2n) = 1.1 %; the fit's own error adds ~0.1 % (6
  // terms from ~3200 training samples) and the binning bias (f''·w²/24 with
  // w = 0.2 in u) 2e-4 in slip. 3.5 % is three standard deviations.
  EXPECT_NEAR(cv.quality.rmse, kSigma, 0.035 * kSigma);
  // The same 7 % on the squared error, times σ²/Var(y) = 0.37, bounds r².
  EXPECT_NEAR(cv.quality.r2, 1.0 - kSigma * kSigma / variance, 0.03);
  // Sharper: against the truth's r² on these very draws the held-out fit
  // can lose only its estimation error (~0.002·σ²/Var(y) ≈ 0.001) and gain
  // only by chance correlation of held-out noise with the fit's error (sd
  // ≈ 0.0005): a surface that had seen its held-out samples, or a broken
  // split, would leave this window.
  const double oracle_r2 = 1.0 - noise_squares / sst;
  EXPECT_LT(cv.quality.r2, oracle_r2 + 0.002);
  EXPECT_GT(cv.quality.r2, oracle_r2 - 0.01);
  EXPECT_GT(cv.quality.spearman, 0.7);
  // Every fold is judged on its own held-out samples.
  std::size_t held_out = 0;
  for (const FoldOutcome& f : cv.folds) {
    held_out += f.held_out;
    EXPECT_EQ(f.training_samples + f.held_out, samples.size());
    EXPECT_NEAR(f.rmse, kSigma, 0.1 * kSigma);
  }
  EXPECT_EQ(held_out, samples.size());
}

TEST(CrossValidation, PureNoiseValidatesToANegativeR2) {
  // Slip independent of K: any shape the fit finds is noise, so held-out
  // predictions are worse than the mean and r² must come out below zero
  // (about −0.02 here: 15 terms fitted to ~100 noisy bin means of ~8 samples).
  const SampleSet samples =
      makeTrialSamples(20, 50, 0.1, [](const TerrainCoefficients&) { return 0.3; });
  const CrossValidation cv = crossValidate(samples, kK1K2, {10}, {4});
  EXPECT_LT(cv.quality.r2, 0.0);
  EXPECT_GT(cv.quality.r2, -0.2);
  EXPECT_LT(std::abs(cv.quality.spearman), 0.1);
}

TEST(CrossValidation, HeldOutPredictionsAreThoseOfASurfaceFittedWithoutTheFold) {
  const SampleSet samples = makeTrialSamples(12, 40, 0.05, quadraticInK1K2());
  const CrossValidationOptions options{.folds = 4, .group_by = "trial", .seed = 7};
  FitOptions fit{2};
  fit.ridge_lambda = 1e-3;
  const CrossValidation cv = crossValidate(samples, kK1K2, {6}, fit, options);
  const FoldAssignment a = assignFolds(samples, options);
  for (int f = 0; f < 4; ++f) {
    SampleSet training;
    for (std::size_t s = 0; s < samples.size(); ++s) {
      if (a.fold[s] != f) training.samples.push_back(samples.samples[s]);
    }
    const DecisionSurface surface =
        DecisionSurface::fit(discretiseSamples(training, kK1K2, {6}), fit);
    std::size_t outside = 0;
    for (std::size_t s = 0; s < samples.size(); ++s) {
      if (a.fold[s] != f) continue;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(cv.predictions[s]),
                std::bit_cast<std::uint64_t>(surface.evaluate(samples.samples[s].k)))
          << "sample " << s;
      outside += surface.inBounds(samples.samples[s].k) ? 0 : 1;
    }
    EXPECT_EQ(cv.folds[static_cast<std::size_t>(f)].outside_training_bounds, outside);
    EXPECT_EQ(cv.folds[static_cast<std::size_t>(f)].training_samples, training.size());
  }
  // The pooled metrics are those of the pooled predictions.
  std::vector<double> observed;
  for (const Sample& s : samples.samples)
    observed.push_back(s.slip);
  const PredictionQuality q = predictionQuality(cv.predictions, observed);
  EXPECT_EQ(q.rmse, cv.quality.rmse);
  EXPECT_EQ(q.r2, cv.quality.r2);
  EXPECT_EQ(q.spearman, cv.quality.spearman);
}

TEST(CrossValidation, HeldOutSamplesOutsideTheTrainingBoundsArePredictedAndCounted) {
  SampleSet samples = makeTrialSamples(10, 30, 0.02, quadraticInK1K2());
  // Trial 3 stands on K1 beyond every other trial: held out, its 30 stances
  // lie outside the other folds' training bounds.
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (trialOf(samples, s) == "3") samples.samples[s].k.k1 = 0.06;
  }
  const CrossValidation cv = crossValidate(samples, kK1K2, {5}, {1});
  const FoldAssignment a = assignFolds(samples, {});
  const int edge_fold = foldOfTrial(samples, a).at("3");
  EXPECT_GE(cv.folds[static_cast<std::size_t>(edge_fold)].outside_training_bounds, 30u);
  EXPECT_GE(cv.outside_training_bounds, 30u);
  EXPECT_LT(cv.outside_training_bounds, samples.size() / 2);
  EXPECT_EQ(cv.quality.n, samples.size());
  for (const double p : cv.predictions)
    EXPECT_TRUE(std::isfinite(p));
  const SurfaceValidation record = surfaceValidation(cv);
  EXPECT_EQ(record.outside_training_bounds, cv.outside_training_bounds);
  EXPECT_EQ(record.n, samples.size());
  EXPECT_EQ(record.group_by, "trial");
  EXPECT_NO_THROW(record.validate());
}

TEST(CrossValidation, GroupsNeverStraddleFoldsAndTheAssignmentIsDeterministic) {
  const SampleSet samples = makeTrialSamples(23, 17, 0.05, quadraticInK1K2());
  const FoldAssignment a = assignFolds(samples, {});
  EXPECT_EQ(a.folds, 5);
  EXPECT_EQ(a.groups, 23u);
  // Every stance of a trial is in its trial's fold.
  std::map<std::string, std::set<int>> folds_of_trial;
  for (std::size_t s = 0; s < samples.size(); ++s)
    folds_of_trial[trialOf(samples, s)].insert(a.fold[s]);
  ASSERT_EQ(folds_of_trial.size(), 23u);
  for (const auto& [trial, folds] : folds_of_trial)
    EXPECT_EQ(folds.size(), 1u) << "trial " << trial;
  // Round-robin: 23 groups in 5 folds are 5, 5, 5, 4, 4.
  std::vector<int> groups_per_fold(5, 0);
  for (const int f : a.group_folds)
    ++groups_per_fold[static_cast<std::size_t>(f)];
  std::sort(groups_per_fold.begin(), groups_per_fold.end());
  EXPECT_EQ(groups_per_fold, (std::vector<int>{4, 4, 5, 5, 5}));
  // The keys are sorted as text and group_folds follows them.
  EXPECT_TRUE(std::is_sorted(a.group_keys.begin(), a.group_keys.end()));
  for (std::size_t g = 0; g < a.group_keys.size(); ++g) {
    EXPECT_EQ(foldOfTrial(samples, a).at(a.group_keys[g]), a.group_folds[g]);
  }

  // Deterministic, and the same whatever the order of the rows.
  EXPECT_EQ(assignFolds(samples, {}).fold, a.fold);
  const SampleSet shuffled = shuffledRows(samples, 99);
  const FoldAssignment b = assignFolds(shuffled, {});
  EXPECT_EQ(foldOfTrial(shuffled, b), foldOfTrial(samples, a));
  EXPECT_EQ(b.group_folds, a.group_folds);
  // So are the validation's numbers (up to the order of summation).
  const CrossValidation cv_a = crossValidate(samples, kK1K2, {8}, {2});
  const CrossValidation cv_b = crossValidate(shuffled, kK1K2, {8}, {2});
  EXPECT_NEAR(cv_a.quality.rmse, cv_b.quality.rmse, 1e-12);
  EXPECT_NEAR(cv_a.quality.r2, cv_b.quality.r2, 1e-12);
  EXPECT_NEAR(cv_a.quality.spearman, cv_b.quality.spearman, 1e-12);

  // Another seed deals the groups otherwise, still never splitting one.
  const FoldAssignment c = assignFolds(samples, {.folds = 5, .group_by = "trial", .seed = 2});
  EXPECT_NE(c.group_folds, a.group_folds);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    EXPECT_EQ(c.fold[s], foldOfTrial(samples, c).at(trialOf(samples, s)));
  }
  // Grouping by another column (leg: six values) holds out whole legs.
  const FoldAssignment by_leg = assignFolds(samples, {.folds = 3, .group_by = "leg", .seed = 1});
  EXPECT_EQ(by_leg.groups, 6u);
  EXPECT_EQ(by_leg.group_keys, (std::vector<std::string>{"0", "1", "2", "3", "4", "5"}));
}

TEST(CrossValidation, PerSampleFoldsFollowTheRowsWhenAskedFor) {
  const SampleSet samples = makeTrialSamples(2, 21, 0.05, quadraticInK1K2());
  const CrossValidationOptions per_sample{.folds = 4, .group_by = "", .seed = 1};
  const FoldAssignment a = assignFolds(samples, per_sample);
  EXPECT_EQ(a.groups, samples.size());
  EXPECT_TRUE(a.group_keys.empty());
  std::vector<int> per_fold(4, 0);
  for (const int f : a.fold)
    ++per_fold[static_cast<std::size_t>(f)];
  std::sort(per_fold.begin(), per_fold.end());
  EXPECT_EQ(per_fold, (std::vector<int>{10, 10, 11, 11}));
  // Stances of one trial are spread over the folds: that is what grouping prevents.
  std::set<int> folds_of_trial_0;
  for (std::size_t s = 0; s < 21; ++s)
    folds_of_trial_0.insert(a.fold[s]);
  EXPECT_EQ(folds_of_trial_0.size(), 4u);
  // No column is needed.
  SampleSet unlabelled = samples;
  unlabelled.label_names.clear();
  unlabelled.labels.clear();
  EXPECT_EQ(assignFolds(unlabelled, per_sample).fold, a.fold);
}

TEST(CrossValidation, TooFewGroupsOrAMissingColumnIsAClearError) {
  const SampleSet three_trials = makeTrialSamples(3, 50, 0.05, quadraticInK1K2());
  std::string message = errorOf([&] { (void)assignFolds(three_trials, {}); });
  EXPECT_NE(message.find("only 3 distinct values of 'trial'"), std::string::npos) << message;
  EXPECT_NE(message.find("5 folds"), std::string::npos) << message;
  EXPECT_NE(message.find("--folds 3"), std::string::npos) << message;
  EXPECT_NO_THROW((void)assignFolds(three_trials, {.folds = 3, .group_by = "trial", .seed = 1}));
  message = errorOf([&] {
    (void)crossValidate(three_trials, kK1K2, {5}, {1},
                        {.folds = 4, .group_by = "trial", .seed = 1});
  });
  EXPECT_NE(message.find("only 3 distinct values"), std::string::npos) << message;

  SampleSet unlabelled = three_trials;
  unlabelled.label_names = {"terrain"};
  unlabelled.labels.assign(unlabelled.size(), "rough");
  message = errorOf([&] { (void)assignFolds(unlabelled, {}); });
  EXPECT_NE(message.find("column 'trial'"), std::string::npos) << message;
  EXPECT_NE(message.find("descriptive columns: terrain"), std::string::npos) << message;
  EXPECT_NE(message.find("--group-by none"), std::string::npos) << message;

  message = errorOf([&] { (void)assignFolds(three_trials, {.folds = 1}); });
  EXPECT_NE(message.find("at least 2 folds"), std::string::npos) << message;
}

TEST(CrossValidation, AFoldWhoseFitFailsFailsTheValidationAndIsNamed) {
  // K3 varies only in trial 5: the fold that holds it out trains on a
  // constant K3, which no fit of degree ≥ 1 in K3 can use.
  SampleSet samples = makeTrialSamples(10, 30, 0.02, quadraticInK1K2());
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (trialOf(samples, s) != "5") samples.samples[s].k.k3 = 3.0;
  }
  const auto inputs = parseInputList("K1,K2,K3");
  EXPECT_NO_THROW((void)DecisionSurface::fit(discretiseSamples(samples, inputs, {5}), {1}));
  const int fold = foldOfTrial(samples, assignFolds(samples, {})).at("5");
  const std::string message = errorOf([&] { (void)crossValidate(samples, inputs, {5}, {1}); });
  EXPECT_NE(message.find("cross-validation fold " + std::to_string(fold + 1) + " of 5"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("K3 has the same value"), std::string::npos) << message;

  // Too few points for the degree in every fold: the first fold is named.
  const SampleSet plain = makeTrialSamples(10, 30, 0.02, quadraticInK1K2());
  const std::string too_few = errorOf([&] { (void)crossValidate(plain, kK1K2, {2}, {2}); });
  EXPECT_NE(too_few.find("fold 1 of 5"), std::string::npos) << too_few;
  EXPECT_NE(too_few.find("too few points"), std::string::npos) << too_few;
}

}  // namespace
}  // namespace foothold
