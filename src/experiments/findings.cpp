#include "foothold/experiments/findings.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace foothold {
namespace {

constexpr double kRequiredT = 2.0;

}  // namespace

std::string_view toString(Verdict verdict) noexcept {
  switch (verdict) {
    case Verdict::kReproduced:
      return "reproduced";
    case Verdict::kPartly:
      return "partly";
    case Verdict::kNotReproduced:
      return "not reproduced";
  }
  return "?";
}

std::string Comparison::text() const {
  if (runs == 0) return fmt::format("{} vs {}: no paired runs", better, worse);
  std::string falls;
  if (falls_better > 0 || falls_worse > 0) {
    falls = fmt::format(", falls {} vs {}", falls_better, falls_worse);
  }
  return fmt::format("{} vs {}: Δ = {:+.3f} ± {:.3f} (t = {:.1f}, n = {}{})", better, worse,
                     mean_difference, sd_difference, t, runs, falls);
}

Comparison compareConditions(const EvaluationResult& result, std::string_view better,
                             std::string_view worse) {
  Comparison c;
  c.better = std::string(better);
  c.worse = std::string(worse);
  const ConditionSummary* a = result.find(better);
  const ConditionSummary* b = result.find(worse);
  if (a == nullptr || b == nullptr || !a->unavailable.empty() || !b->unavailable.empty()) return c;
  std::vector<double> d;
  for (const EvaluationRun& ra : a->per_run) {
    for (const EvaluationRun& rb : b->per_run) {
      if (ra.run != rb.run || !ra.error.empty() || !rb.error.empty()) continue;
      d.push_back(ra.total_slip - rb.total_slip);
      c.falls_better += ra.fell ? 1 : 0;
      c.falls_worse += rb.fell ? 1 : 0;
    }
  }
  c.runs = static_cast<int>(d.size());
  if (d.empty()) return c;
  double sum = 0.0;
  for (double v : d)
    sum += v;
  c.mean_difference = sum / static_cast<double>(d.size());
  double squares = 0.0;
  for (double v : d)
    squares += (v - c.mean_difference) * (v - c.mean_difference);
  c.sd_difference = d.size() > 1 ? std::sqrt(squares / static_cast<double>(d.size() - 1)) : 0.0;
  if (c.sd_difference > 0.0) {
    c.t = c.mean_difference / (c.sd_difference / std::sqrt(static_cast<double>(d.size())));
  } else {
    c.t = c.mean_difference < 0.0   ? -std::numeric_limits<double>::infinity()
          : c.mean_difference > 0.0 ? std::numeric_limits<double>::infinity()
                                    : 0.0;
  }
  if (c.mean_difference >= 0.0) {
    c.verdict = Verdict::kNotReproduced;
  } else if (c.t <= -kRequiredT && c.falls_better <= c.falls_worse && c.runs > 1) {
    c.verdict = Verdict::kReproduced;
  } else {
    c.verdict = Verdict::kPartly;
  }
  return c;
}

Verdict combineVerdicts(const std::vector<Verdict>& verdicts) noexcept {
  if (verdicts.empty()) return Verdict::kNotReproduced;
  bool all = true, any = false;
  for (Verdict v : verdicts) {
    all = all && v == Verdict::kReproduced;
    any = any || v != Verdict::kNotReproduced;
  }
  if (all) return Verdict::kReproduced;
  return any ? Verdict::kPartly : Verdict::kNotReproduced;
}

}  // namespace foothold
