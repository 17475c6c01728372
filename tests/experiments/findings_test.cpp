// Verdicts: paired comparisons of conditions and their combination.
#include "foothold/experiments/findings.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace foothold {
namespace {

ConditionSummary condition(const std::string& name, std::vector<double> totals,
                           std::vector<bool> falls = {}) {
  ConditionSummary c;
  c.name = name;
  for (std::size_t r = 0; r < totals.size(); ++r) {
    EvaluationRun run;
    run.run = static_cast<int>(r);
    run.total_slip = totals[r];
    run.fell = r < falls.size() && falls[r];
    c.per_run.push_back(run);
  }
  c.runs = static_cast<int>(totals.size());
  return c;
}

EvaluationResult result(std::vector<ConditionSummary> conditions) {
  EvaluationResult r;
  r.conditions = std::move(conditions);
  return r;
}

TEST(Findings, AClearPairedWinIsReproduced) {
  // Differences −0.5, −0.6, −0.4: mean −0.5, sd 0.1, t = −8.66.
  const EvaluationResult r =
      result({condition("a", {2.0, 2.4, 3.0}), condition("b", {2.5, 3.0, 3.4})});
  const Comparison c = compareConditions(r, "a", "b");
  EXPECT_EQ(c.runs, 3);
  EXPECT_NEAR(c.mean_difference, -0.5, 1e-12);
  EXPECT_NEAR(c.sd_difference, 0.1, 1e-12);
  EXPECT_NEAR(c.t, -0.5 / (0.1 / std::sqrt(3.0)), 1e-9);
  EXPECT_EQ(c.verdict, Verdict::kReproduced);
  EXPECT_NE(c.text().find("a vs b"), std::string::npos);
  // The other way round it is not.
  EXPECT_EQ(compareConditions(r, "b", "a").verdict, Verdict::kNotReproduced);
}

TEST(Findings, AWinWithinTheNoiseOrWithMoreFallsIsPartly) {
  // Differences −0.5, +0.4, −0.2: mean −0.1, large spread.
  EXPECT_EQ(
      compareConditions(result({condition("a", {2.0, 3.4, 3.0}), condition("b", {2.5, 3.0, 3.2})}),
                        "a", "b")
          .verdict,
      Verdict::kPartly);
  // Less slip, but it fell (a fall ends the run early, which also saves slip).
  const Comparison fell = compareConditions(
      result({condition("a", {1.0, 1.1, 1.2}, {true}), condition("b", {2.0, 2.2, 2.1})}), "a", "b");
  EXPECT_EQ(fell.falls_better, 1);
  EXPECT_EQ(fell.verdict, Verdict::kPartly);
  // One run cannot show more than a hint.
  EXPECT_EQ(
      compareConditions(result({condition("a", {1.0}), condition("b", {2.0})}), "a", "b").verdict,
      Verdict::kPartly);
}

TEST(Findings, MissingOrUnavailableConditionsAreNotReproduced) {
  ConditionSummary gone = condition("a", {});
  gone.unavailable = "not learned";
  const EvaluationResult r = result({gone, condition("b", {1.0, 2.0})});
  EXPECT_EQ(compareConditions(r, "a", "b").verdict, Verdict::kNotReproduced);
  EXPECT_EQ(compareConditions(r, "zzz", "b").runs, 0);
}

TEST(Findings, CombinesVerdicts) {
  using enum Verdict;
  EXPECT_EQ(combineVerdicts({kReproduced, kReproduced}), kReproduced);
  EXPECT_EQ(combineVerdicts({kReproduced, kNotReproduced}), kPartly);
  EXPECT_EQ(combineVerdicts({kPartly, kPartly}), kPartly);
  EXPECT_EQ(combineVerdicts({kNotReproduced, kNotReproduced}), kNotReproduced);
  EXPECT_EQ(combineVerdicts({}), kNotReproduced);
  EXPECT_EQ(toString(kNotReproduced), "not reproduced");
}

}  // namespace
}  // namespace foothold
