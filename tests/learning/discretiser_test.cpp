#include "foothold/learning/discretiser.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "foothold/core/error.hpp"
#include "learning/synthetic_samples.hpp"

namespace foothold {
namespace {

SampleSet handMadeSamples() {
  // K1 in [0, 1], K2 in [0, 2]; with 2 bins the bins are K1 [0, .5) [.5, 1],
  // K2 [0, 1) [1, 2].
  SampleSet s;
  s.samples = {{{0.0, 0.0, 0, 0}, 1.0}, {{0.2, 0.5, 0, 0}, 3.0},  // bin (0, 0)
               {{0.9, 0.1, 0, 0}, 5.0},                           // bin (1, 0)
               {{1.0, 2.0, 0, 0}, 7.0}, {{0.6, 1.5, 0, 0}, 8.0},  // bin (1, 1)
               {{0.5, 1.0, 0, 0}, 9.0}};                          // bin (1, 1): on both lower edges
  return s;
}

TEST(Discretiser, GivesBinCentresMeansAndCounts) {
  const TrainingPoints p = discretiseSamples(handMadeSamples(), parseInputList("K1,K2"), {2});
  ASSERT_EQ(p.size(), 3);
  EXPECT_EQ(p.bins_per_axis, 2);
  EXPECT_EQ(p.sample_count, 6u);
  EXPECT_DOUBLE_EQ(p.lower[0], 0.0);
  EXPECT_DOUBLE_EQ(p.upper[0], 1.0);
  EXPECT_DOUBLE_EQ(p.upper[1], 2.0);
  // Bins in increasing order, first input slowest: (0,0), (1,0), (1,1).
  EXPECT_DOUBLE_EQ(p.x(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(p.x(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(p.slip[0], 2.0);
  EXPECT_EQ(p.counts[0], 2);
  EXPECT_DOUBLE_EQ(p.x(1, 0), 0.75);
  EXPECT_DOUBLE_EQ(p.x(1, 1), 0.5);
  EXPECT_DOUBLE_EQ(p.slip[1], 5.0);
  EXPECT_EQ(p.counts[1], 1);
  EXPECT_DOUBLE_EQ(p.x(2, 0), 0.75);
  EXPECT_DOUBLE_EQ(p.x(2, 1), 1.5);
  EXPECT_DOUBLE_EQ(p.slip[2], 8.0);
  EXPECT_EQ(p.counts[2], 3);
}

TEST(Discretiser, ConservesSamplesAndSlipForAnySubsetOfInputs) {
  const SampleSet s = testing::makeSyntheticSamples(
      3000, 0.05, [](const TerrainCoefficients& k) { return k.k1 + k.k2 + k.k3 + k.k4; });
  const double total_slip = std::accumulate(s.samples.begin(), s.samples.end(), 0.0,
                                            [](double a, const Sample& x) { return a + x.slip; });
  for (const char* inputs : {"K1", "K4", "K2,K4", "K1,K2,K3", "K3,K1,K4,K2"}) {
    const TrainingPoints p = discretiseSamples(s, parseInputList(inputs), {7});
    const int count = std::accumulate(p.counts.begin(), p.counts.end(), 0);
    EXPECT_EQ(count, 3000) << inputs;
    double slip = 0.0;
    for (Eigen::Index i = 0; i < p.size(); ++i)
      slip += p.slip[i] * p.counts[i];
    EXPECT_NEAR(slip, total_slip, 1e-9 * std::abs(total_slip)) << inputs;
    const auto d = static_cast<Eigen::Index>(parseInputList(inputs).size());
    EXPECT_LE(p.size(), static_cast<Eigen::Index>(std::pow(7, d))) << inputs;
    // Every centre lies inside the bounds, on the bin lattice.
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      for (Eigen::Index a = 0; a < d; ++a) {
        const double w = (p.upper[a] - p.lower[a]) / 7;
        const double b = (p.x(i, a) - p.lower[a]) / w - 0.5;
        EXPECT_NEAR(b, std::round(b), 1e-9);
        EXPECT_GE(b, -1e-9);
        EXPECT_LE(b, 6 + 1e-9);
      }
    }
  }
}

TEST(Discretiser, ConstantInputGivesOneBinAtItsValue) {
  SampleSet s = handMadeSamples();
  for (auto& sample : s.samples)
    sample.k.k3 = 3.0;
  const TrainingPoints p = discretiseSamples(s, parseInputList("K3"), {5});
  ASSERT_EQ(p.size(), 1);
  EXPECT_DOUBLE_EQ(p.x(0, 0), 3.0);
  EXPECT_EQ(p.counts[0], 6);
  EXPECT_DOUBLE_EQ(p.slip[0], 33.0 / 6.0);
}

TEST(Discretiser, RejectsBadParametersAndInputs) {
  const SampleSet s = handMadeSamples();
  EXPECT_THROW((void)discretiseSamples(s, parseInputList("K1"), {0}), InputError);
  EXPECT_THROW((void)discretiseSamples(s, {}, {3}), InputError);
  EXPECT_THROW((void)discretiseSamples(s, {CoefficientId::kK1, CoefficientId::kK1}, {3}),
               InputError);
  EXPECT_THROW((void)discretiseSamples(SampleSet{}, parseInputList("K1"), {3}), InputError);
  SampleSet with_nan = s;
  with_nan.samples[2].k.k2 = std::nan("");
  EXPECT_THROW((void)discretiseSamples(with_nan, parseInputList("K1,K2"), {3}), InputError);
  EXPECT_NO_THROW((void)discretiseSamples(with_nan, parseInputList("K1"), {3}));
}

TEST(Discretiser, RawPointsKeepEverySample) {
  const TrainingPoints p = trainingPointsFromSamples(handMadeSamples(), parseInputList("K2,K1"));
  ASSERT_EQ(p.size(), 6);
  EXPECT_EQ(p.bins_per_axis, 0);
  EXPECT_DOUBLE_EQ(p.x(1, 0), 0.5);  // K2 of sample 1
  EXPECT_DOUBLE_EQ(p.x(1, 1), 0.2);  // K1 of sample 1
  EXPECT_DOUBLE_EQ(p.slip[4], 8.0);
  EXPECT_EQ(p.counts, std::vector<int>(6, 1));
}

}  // namespace
}  // namespace foothold
