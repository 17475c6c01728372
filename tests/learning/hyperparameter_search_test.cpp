#include "foothold/learning/hyperparameter_search.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "foothold/core/error.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::errorOf;
using testing::makeTrialSamples;
using testing::ScaledPolynomial;

const std::vector<CoefficientId> kK1K2 = {CoefficientId::kK1, CoefficientId::kK2};

HyperparameterCandidate candidate(int degree, int bins, double lambda, double r2) {
  HyperparameterCandidate c;
  c.degree = degree;
  c.bins_per_axis = bins;
  c.ridge_lambda = lambda;
  c.quality.n = 100;
  c.quality.r2 = r2;
  return c;
}

TEST(HyperparameterSearch, TheChoiceIsTheHighestR2AndTheSimplestAmongTies) {
  using C = std::vector<HyperparameterCandidate>;
  EXPECT_EQ(chooseCandidate(C{candidate(3, 10, 0, 0.5), candidate(2, 10, 0, 0.6)}), 1u);
  // Ties: lower degree first, then fewer bins, then the larger λ.
  EXPECT_EQ(chooseCandidate(C{candidate(3, 5, 0.1, 0.6), candidate(2, 15, 0, 0.6)}), 1u);
  EXPECT_EQ(chooseCandidate(C{candidate(2, 10, 0.1, 0.6), candidate(2, 8, 0, 0.6)}), 1u);
  EXPECT_EQ(chooseCandidate(C{candidate(2, 8, 0.001, 0.6), candidate(2, 8, 0.01, 0.6)}), 1u);
  // "Tied" is within kValidationR2Tie, not further.
  EXPECT_EQ(
      chooseCandidate(C{candidate(3, 8, 0, 0.6 + 0.5 * kValidationR2Tie), candidate(2, 8, 0, 0.6)}),
      1u);
  EXPECT_EQ(
      chooseCandidate(C{candidate(3, 8, 0, 0.6 + 2 * kValidationR2Tie), candidate(2, 8, 0, 0.6)}),
      0u);
  // Negative r² competes like any other; failed and undefined ones never win.
  C c{candidate(1, 5, 0, -0.2), candidate(1, 8, 0, 0.9), candidate(1, 10, 0, std::nan(""))};
  c[1].failure = "fold 2 of 5: too few points";
  EXPECT_EQ(chooseCandidate(c), 0u);
  c[0].failure = "fold 1 of 5: too few points";
  EXPECT_EQ(chooseCandidate(c), std::nullopt);
  EXPECT_EQ(chooseCandidate(C{}), std::nullopt);
}

TEST(HyperparameterSearch, RankingPutsTheChosenFirstAndFailuresLast) {
  HyperparameterSearch s;
  s.candidates = {candidate(1, 5, 0, 0.3), candidate(2, 5, 0, 0.5), candidate(3, 5, 0, 0.4),
                  candidate(4, 5, 0, std::nan(""))};
  s.candidates[0].failure = "broken";
  s.best = 1;
  EXPECT_EQ(s.ranking(), (std::vector<std::size_t>{1, 2, 3, 0}));
  // A chosen candidate that won a tie leads; the rest follow by r².
  s.candidates = {candidate(1, 5, 0, 0.1), candidate(3, 5, 0, 0.6 + 0.5 * kValidationR2Tie),
                  candidate(2, 5, 0, 0.6), candidate(4, 5, 0, 0.3)};
  s.best = *chooseCandidate(s.candidates);
  EXPECT_EQ(s.best, 2u);
  EXPECT_EQ(s.ranking(), (std::vector<std::size_t>{2, 1, 3, 0}));
}

TEST(HyperparameterSearch, TheGridIsChecked) {
  HyperparameterGrid grid;
  EXPECT_EQ(grid.size(), 64u);
  EXPECT_NO_THROW(grid.validate());
  grid.degrees.clear();
  EXPECT_NE(errorOf([&] { grid.validate(); }).find("no degree"), std::string::npos);
  grid = {};
  grid.bins_per_axis = {5, 8, 5};
  EXPECT_NE(errorOf([&] { grid.validate(); }).find("listed twice"), std::string::npos);
  grid = {};
  grid.ridge_lambdas = {0.0, -1.0};
  EXPECT_NE(errorOf([&] { grid.validate(); }).find("ridge_lambda"), std::string::npos);
  grid = {};
  grid.degrees = {1, kMaxPolynomialDegree + 1};
  EXPECT_THROW(grid.validate(), InputError);
}

TEST(HyperparameterSearch, FailedCandidatesAreReportedNotFatal) {
  // Two bins per axis give 4 points: too few for the 6 terms of degree 2
  // without a penalty, enough with one.
  const SampleSet samples =
      makeTrialSamples(20, 40, 0.05, [](const TerrainCoefficients& k) { return 0.2 + 3 * k.k2; });
  HyperparameterGrid grid;
  grid.degrees = {1, 2};
  grid.bins_per_axis = {2, 8};
  grid.ridge_lambdas = {0.0, 0.01};
  const HyperparameterSearch s = searchHyperparameters(samples, kK1K2, grid, {}, {});
  ASSERT_EQ(s.candidates.size(), 8u);
  EXPECT_EQ(s.groups, 20u);
  // Grid order: degree slowest, λ fastest.
  const HyperparameterCandidate& failed = s.candidates[4];
  EXPECT_EQ(failed.degree, 2);
  EXPECT_EQ(failed.bins_per_axis, 2);
  EXPECT_EQ(failed.ridge_lambda, 0.0);
  EXPECT_FALSE(failed.validated());
  EXPECT_NE(failed.failure.find("fold 1 of 5"), std::string::npos) << failed.failure;
  EXPECT_NE(failed.failure.find("too few points"), std::string::npos) << failed.failure;
  EXPECT_TRUE(s.candidates[5].validated()) << s.candidates[5].failure;
  for (std::size_t i = 0; i < s.candidates.size(); ++i) {
    if (i != 4) {
      EXPECT_TRUE(s.candidates[i].validated()) << i << ": " << s.candidates[i].failure;
    }
  }
  EXPECT_EQ(s.ranking().back(), 4u);
  EXPECT_TRUE(s.chosen().validated());

  // When nothing can be validated the search fails, saying why.
  grid.degrees = {2};
  grid.bins_per_axis = {2};
  grid.ridge_lambdas = {0.0};
  const std::string message =
      errorOf([&] { (void)searchHyperparameters(samples, kK1K2, grid, {}, {}); });
  EXPECT_NE(
      message.find("none of the 1 candidates could be validated (degree 2, 2 bins, ridge 0: "),
      std::string::npos)
      << message;
  EXPECT_NE(message.find("too few points"), std::string::npos) << message;
  // Errors of the split itself are not a candidate's failure.
  EXPECT_NE(errorOf([&] {
              (void)searchHyperparameters(samples, kK1K2, {}, {},
                                          {.folds = 30, .group_by = "trial", .seed = 1});
            }).find("only 20 distinct values"),
            std::string::npos);
}

TEST(HyperparameterSearch, TheChosenNumbersAreThoseOfItsCrossValidation) {
  const SampleSet samples = makeTrialSamples(
      20, 60, 0.05, [](const TerrainCoefficients& k) { return 0.2 + 3 * k.k2 + 40 * k.k1 * k.k1; });
  HyperparameterGrid grid;
  grid.degrees = {1, 2, 3};
  grid.bins_per_axis = {5, 10};
  grid.ridge_lambdas = {0.0, 0.01};
  const CrossValidationOptions options{.folds = 4, .group_by = "trial", .seed = 3};
  const HyperparameterSearch s = searchHyperparameters(samples, kK1K2, grid, {}, options);
  for (const HyperparameterCandidate& c : s.candidates) {
    FitOptions fit{c.degree};
    fit.ridge_lambda = c.ridge_lambda;
    const CrossValidation cv =
        crossValidate(samples, kK1K2, DiscretiserParams{c.bins_per_axis}, fit, options);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(c.quality.r2),
              std::bit_cast<std::uint64_t>(cv.quality.r2));
    EXPECT_EQ(c.quality.rmse, cv.quality.rmse);
    EXPECT_EQ(c.outside_training_bounds, cv.outside_training_bounds);
  }
  for (const HyperparameterCandidate& c : s.candidates) {
    EXPECT_LE(c.quality.r2, s.chosen().quality.r2 + kValidationR2Tie);
  }
  // The surface's record: the chosen candidate's numbers, what was searched.
  SurfaceValidation v = surfaceValidation(s);
  EXPECT_NO_THROW(v.validate());
  EXPECT_EQ(v.r2, s.chosen().quality.r2);
  EXPECT_EQ(v.rmse, s.chosen().quality.rmse);
  EXPECT_EQ(v.spearman, s.chosen().quality.spearman);
  EXPECT_EQ(v.n, samples.size());
  EXPECT_EQ(v.folds, 4);
  EXPECT_EQ(v.seed, 3u);
  EXPECT_EQ(v.candidates, 12);
  EXPECT_TRUE(v.degree_searched && v.bins_searched && v.ridge_searched);
  // A hyperparameter with one value in the grid was given, not chosen.
  grid.bins_per_axis = {10};
  v = surfaceValidation(searchHyperparameters(samples, kK1K2, grid, {}, options));
  EXPECT_EQ(v.candidates, 6);
  EXPECT_TRUE(v.degree_searched);
  EXPECT_FALSE(v.bins_searched);
  EXPECT_TRUE(v.ridge_searched);
}

TEST(HyperparameterSearch, PicksTheTrueDegreeOfSyntheticData) {
  // Slip = a polynomial of known degree in K1, K2 + N(0, 0.05²), 5000
  // stances in 50 trials. A lower degree misses a real term (r² lower by
  // ≥ 0.01); a higher one only fits noise, which the held-out folds do not
  // reward, so it ties at best (within kValidationR2Tie) and the simpler wins.
  // Searched over degrees 1..5 and the default bins and λ, for three data seeds
  // and two true degrees.
  const ScaledPolynomial quadratic{
      kK1K2, PolynomialBasis(2, 2), {0.30, 0.10, 0.20, 0.08, -0.05, 0.10}, {}};
  const ScaledPolynomial cubic{kK1K2,
                               PolynomialBasis(2, 3),
                               {0.30, 0.10, 0.20, 0.08, -0.05, 0.10, 0.10, 0.0, -0.06, 0.08},
                               {}};
  HyperparameterGrid grid;
  grid.degrees = {1, 2, 3, 4, 5};
  for (const ScaledPolynomial* truth : {&quadratic, &cubic}) {
    const int true_degree = truth->basis.degree();
    for (const std::uint64_t seed : {1, 2, 3}) {
      const SampleSet samples = makeTrialSamples(50, 100, 0.05, *truth, seed);
      const HyperparameterSearch s = searchHyperparameters(samples, kK1K2, grid, {}, {});
      EXPECT_EQ(s.chosen().degree, true_degree) << "seed " << seed;
      // Each degree short of the truth is clearly worse than the chosen. (Of
      // the others, degree 5 on 5 bins per axis cannot be fitted without a
      // penalty: five distinct values do not determine u⁵.)
      for (const HyperparameterCandidate& c : s.candidates) {
        if (c.degree < true_degree) {
          ASSERT_TRUE(c.validated()) << c.failure;
          EXPECT_LT(c.quality.r2, s.chosen().quality.r2 - 0.01) << "degree " << c.degree;
        }
      }
    }
  }
}

}  // namespace
}  // namespace foothold
