#include "foothold/learning/learning_curve.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>

#include "foothold/core/error.hpp"
#include "learning/synthetic_samples.hpp"

namespace foothold {
namespace {

using testing::makeTrialSamples;
using testing::ScaledPolynomial;

const std::vector<CoefficientId> kK1K2 = {CoefficientId::kK1, CoefficientId::kK2};

// slip = 0.30 + 0.10 u1 + 0.20 u2 + 0.04 u1² − 0.03 u1 u2 + 0.06 u2²:
// Var = 0.0172 for u uniform on [−1, 1]² (as in cross_validation_test.cpp).
ScaledPolynomial quadraticInK1K2() {
  return {kK1K2, PolynomialBasis(2, 2), {0.30, 0.10, 0.20, 0.04, -0.03, 0.06}, {}};
}

std::set<std::string> trialsOf(const SampleSet& set) {
  std::set<std::string> trials;
  for (std::size_t s = 0; s < set.size(); ++s)
    trials.insert(set.labels[s * set.label_names.size()]);
  return trials;
}

TEST(LearningCurve, SizesDoubleFromTheFoldCountToEveryGroup) {
  EXPECT_EQ(learningCurveSizes(24, 5), (std::vector<std::size_t>{5, 10, 20, 24}));
  EXPECT_EQ(learningCurveSizes(40, 5), (std::vector<std::size_t>{5, 10, 20, 40}));
  EXPECT_EQ(learningCurveSizes(5, 5), (std::vector<std::size_t>{5}));
  EXPECT_TRUE(learningCurveSizes(4, 5).empty());
}

TEST(LearningCurve, DrawsWholeTrialsAndEveryLargerDrawHoldsTheSmaller) {
  const SampleSet samples = makeTrialSamples(30, 7, 0.1, quadraticInK1K2());
  std::set<std::string> previous;
  for (const std::size_t n : {3u, 8u, 17u, 30u}) {
    const SampleSet draw = drawGroups(samples, "trial", n, 4);
    const std::set<std::string> trials = trialsOf(draw);
    EXPECT_EQ(trials.size(), n);
    EXPECT_EQ(draw.size(), 7 * n) << "every stance of a drawn trial, and no other";
    EXPECT_EQ(draw.labels.size(), draw.size() * 2);
    for (const std::string& t : previous)
      EXPECT_TRUE(trials.count(t)) << "trial " << t << " left a larger draw";
    previous = trials;
  }
  // The draw depends on the seed, and all groups give back every sample in order.
  EXPECT_NE(trialsOf(drawGroups(samples, "trial", 8, 4)),
            trialsOf(drawGroups(samples, "trial", 8, 5)));
  const SampleSet all = drawGroups(samples, "trial", 30, 4);
  ASSERT_EQ(all.size(), samples.size());
  for (std::size_t s = 0; s < all.size(); ++s)
    EXPECT_EQ(all.samples[s].slip, samples.samples[s].slip);
  EXPECT_EQ(countGroups(samples, "trial"), 30u);
  EXPECT_EQ(countGroups(samples, ""), samples.size());
  EXPECT_THROW((void)drawGroups(samples, "trial", 31, 4), InputError);
  EXPECT_THROW((void)drawGroups(samples, "terrain", 3, 4), InputError);
}

TEST(LearningCurve, HeldOutSkillGrowsWithTrialsTowardsTheNoiseFloor) {
  // A right model (degree 2, 6 terms) learned from more trials predicts
  // held-out slip better, up to the noise: with σ = 0.1 and Var(signal) =
  // 0.0172 the best r² is 1 − σ²/(0.0172 + σ²) ≈ 0.63. From 5 trials of 4
  // stances each fold fits 6 terms to the bin means of ~16 samples, which
  // adds at least σ²·6/16 to the squared error, i.e. costs over 0.14 of r²;
  // a single draw of 20 samples is noisy, so both ends are averaged over 10
  // draws (fold seeds).
  constexpr double kSigma = 0.1;
  const SampleSet samples = makeTrialSamples(80, 4, kSigma, quadraticInK1K2());
  const std::vector<std::size_t> sizes = learningCurveSizes(80, 5);
  ASSERT_EQ(sizes, (std::vector<std::size_t>{5, 10, 20, 40, 80}));
  double small_r2 = 0.0, full_r2 = 0.0;
  constexpr int kDraws = 10;
  for (int seed = 1; seed <= kDraws; ++seed) {
    CrossValidationOptions cv;
    cv.seed = static_cast<std::uint64_t>(seed);
    const std::vector<LearningCurvePoint> curve =
        learningCurve(samples, kK1K2, {10}, {2}, cv, sizes);
    ASSERT_EQ(curve.size(), sizes.size());
    for (std::size_t i = 0; i < curve.size(); ++i) {
      EXPECT_EQ(curve[i].groups, sizes[i]);
      EXPECT_EQ(curve[i].samples, 4 * sizes[i]);
      ASSERT_TRUE(curve[i].error.empty()) << curve[i].error;
      EXPECT_EQ(curve[i].quality.n, curve[i].samples);
    }
    small_r2 += curve.front().quality.r2 / kDraws;
    full_r2 += curve.back().quality.r2 / kDraws;
  }
  const double ceiling = 1.0 - kSigma * kSigma / (0.0172 + kSigma * kSigma);
  // 320 samples in 10 × 10 bins (about 3 per bin mean) come within 0.15 of
  // the ceiling (0.53 measured) and cannot pass it; 20 samples fall far short
  // (0.09 measured).
  EXPECT_LT(full_r2, ceiling + 0.03);
  EXPECT_GT(full_r2, ceiling - 0.15);
  EXPECT_LT(small_r2, full_r2 - 0.2);
}

TEST(LearningCurve, ADrawTooSmallForTheFitIsAPointWithItsReason) {
  // Degree 4 in two inputs needs 15 bins; 5 trials of 2 stances leave 8
  // training samples per fold.
  const SampleSet samples = makeTrialSamples(40, 2, 0.1, quadraticInK1K2());
  const std::vector<LearningCurvePoint> curve =
      learningCurve(samples, kK1K2, {10}, {4}, CrossValidationOptions{}, {5, 40});
  ASSERT_EQ(curve.size(), 2u);
  EXPECT_FALSE(curve[0].error.empty());
  EXPECT_EQ(curve[0].quality.n, 0u);
  EXPECT_TRUE(curve[1].error.empty()) << curve[1].error;
  EXPECT_EQ(curve[1].quality.n, 80u);
}

}  // namespace
}  // namespace foothold
