#include "foothold/learning/prediction_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace foothold {
namespace {

using V = std::vector<double>;

TEST(PredictionQuality, AverageRanksShareTiedRanks) {
  EXPECT_EQ(averageRanks(V{5, 1, 5}), (V{2.5, 1, 2.5}));
  EXPECT_EQ(averageRanks(V{3, 1, 2}), (V{3, 1, 2}));
  // Three-way tie over ranks 2..4 and a pair over 5..6.
  EXPECT_EQ(averageRanks(V{0.1, 0.2, 0.2, 0.2, 0.9, 0.9}), (V{1, 3, 3, 3, 5.5, 5.5}));
  EXPECT_EQ(averageRanks(V{7, 7, 7}), (V{2, 2, 2}));
  EXPECT_TRUE(averageRanks(V{}).empty());
}

TEST(PredictionQuality, SpearmanOfHandComputedCases) {
  // Monotone, whatever the spacing: +1 and −1.
  EXPECT_DOUBLE_EQ(spearmanCorrelation(V{1, 2, 3, 4}, V{10, 20, 300, 4000}), 1.0);
  EXPECT_DOUBLE_EQ(spearmanCorrelation(V{1, 2, 3, 4}, V{4, 3, 2, 1}), -1.0);
  // No ties: ρ = 1 − 6Σd²/(n(n²−1)). Ranks a = 1,2,3,4,5, b = 2,1,4,3,5:
  // Σd² = 4, ρ = 1 − 24/120 = 0.8.
  EXPECT_NEAR(spearmanCorrelation(V{1, 2, 3, 4, 5}, V{0.2, 0.1, 0.4, 0.3, 0.5}), 0.8, 1e-15);
  // Ties in one variable: a = 1,2,3,4 ranks 1..4, b = {1, 2, 2, 3} ranks
  // 1, 2.5, 2.5, 4. Centred: a −1.5,−.5,.5,1.5; b −1.5,0,0,1.5.
  // Σab = 4.5, Σa² = 5, Σb² = 4.5, ρ = 4.5/sqrt(22.5) = 0.948683…
  EXPECT_NEAR(spearmanCorrelation(V{1, 2, 3, 4}, V{1, 2, 2, 3}), 4.5 / std::sqrt(22.5), 1e-15);
  // Ties in both: a = {1, 1, 2} ranks 1.5, 1.5, 3; b = {5, 6, 6} ranks 1, 2.5, 2.5.
  // Centred a −.5,−.5,1; b −1,.5,.5. Σab = .5 −.25 +.5 = .75, Σa² = 1.5,
  // Σb² = 1.5, ρ = 0.5. (The no-ties formula 1 − 6Σd²/(n(n²−1)) would give 0.625.)
  EXPECT_NEAR(spearmanCorrelation(V{1, 1, 2}, V{5, 6, 6}), 0.5, 1e-15);
  // Undefined when one side is constant or there is a single pair.
  EXPECT_TRUE(std::isnan(spearmanCorrelation(V{1, 2, 3}, V{4, 4, 4})));
  EXPECT_TRUE(std::isnan(spearmanCorrelation(V{1}, V{2})));
  EXPECT_THROW((void)spearmanCorrelation(V{1, 2}, V{1}), std::invalid_argument);
}

TEST(PredictionQuality, RmseAndR2OfHandComputedCases) {
  // observed 1, 2, 3 (mean 2, SST = 2); predicted 1, 2, 4: SSE = 1.
  PredictionQuality q = predictionQuality(V{1, 2, 4}, V{1, 2, 3});
  EXPECT_EQ(q.n, 3u);
  EXPECT_DOUBLE_EQ(q.rmse, std::sqrt(1.0 / 3.0));
  EXPECT_DOUBLE_EQ(q.r2, 0.5);
  EXPECT_DOUBLE_EQ(q.spearman, 1.0);
  // Predicting the mean gives r² = 0; anything worse is negative, unclipped:
  // predicted 3, 2, 1 against 1, 2, 3: SSE = 8, r² = 1 − 8/2 = −3.
  EXPECT_DOUBLE_EQ(predictionQuality(V{2, 2, 2}, V{1, 2, 3}).r2, 0.0);
  q = predictionQuality(V{3, 2, 1}, V{1, 2, 3});
  EXPECT_DOUBLE_EQ(q.r2, -3.0);
  EXPECT_DOUBLE_EQ(q.spearman, -1.0);
  EXPECT_DOUBLE_EQ(predictionQuality(V{1, 2, 3}, V{1, 2, 3}).r2, 1.0);
  // Constant observations: r² is undefined, not ±∞.
  EXPECT_TRUE(std::isnan(predictionQuality(V{1, 2}, V{3, 3}).r2));
  EXPECT_THROW((void)predictionQuality(V{}, V{}), std::invalid_argument);
  EXPECT_THROW((void)predictionQuality(V{std::nan("")}, V{1}), std::invalid_argument);
}

}  // namespace
}  // namespace foothold
