// The paper's findings and plain verdicts on them.
//
// A reproduction sets each finding of the paper (docs/design.md "The paper's
// findings") beside foothold's measured number and a verdict — reproduced,
// partly, or not reproduced — decided by a rule fixed before any number is seen
// and written next to the verdict, never by hand.
//
// Fig. 7's findings compare conditions. All conditions walk the same
// terrains with the same walk seeds, so the comparison is paired: for each
// run r, d_r = A_r − B_r of the accumulated slippage, and
// t = mean(d) / (sd(d)/√n). "A beats B" is
//   reproduced      mean(d) < 0, t ≤ −2 over n ≥ 2 runs, and A fell no more often than B;
//   partly          mean(d) < 0 otherwise (within the run-to-run noise, or more falls);
//   not reproduced  mean(d) ≥ 0, or either condition has no numbers.
// A finding made of several comparisons is reproduced when all are,
// not reproduced when none is even partly, and partly otherwise.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "foothold/experiments/fig7_evaluation.hpp"

namespace foothold {

/// The verdict on one finding.
enum class Verdict { kReproduced, kPartly, kNotReproduced };

/// "reproduced", "partly", "not reproduced".
[[nodiscard]] std::string_view toString(Verdict verdict) noexcept;

/// A paired comparison "better beats worse" on accumulated slippage.
struct Comparison {
  std::string better, worse;     ///< condition names
  int runs = 0;                  ///< paired runs with numbers in both
  double mean_difference = 0.0;  ///< mean of better − worse (negative = better wins)
  double sd_difference = 0.0;    ///< sample standard deviation of the differences
  double t = 0.0;                ///< mean / (sd / √n); ±inf when sd = 0
  int falls_better = 0, falls_worse = 0;
  Verdict verdict = Verdict::kNotReproduced;

  /// "primitives-K1K2 vs random-K1K2: −0.53 ± 0.12 (t = −7.6, n = 3)".
  [[nodiscard]] std::string text() const;
};

/// Compares two conditions of `result` (see the header comment). A missing
/// or unavailable condition gives runs = 0 and kNotReproduced.
[[nodiscard]] Comparison compareConditions(const EvaluationResult& result, std::string_view better,
                                           std::string_view worse);

/// The combined verdict of several (see the header comment); kNotReproduced for none.
[[nodiscard]] Verdict combineVerdicts(const std::vector<Verdict>& verdicts) noexcept;

/// One finding in the report.
struct Finding {
  std::string id;        ///< short key, e.g. "fig7.primitives_beat_random"
  std::string figure;    ///< "Fig. 7"
  std::string paper;     ///< the paper's statement
  std::string measured;  ///< foothold's numbers, in words
  Verdict verdict = Verdict::kNotReproduced;
  std::string rule;  ///< how the verdict was decided
};

}  // namespace foothold
