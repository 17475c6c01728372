// The paper's findings, each decided from a reproduction's measurements by a
// fixed rule (findings.hpp): the ambiguity of Figs. 4/5, the comparisons of
// Fig. 7 and the rocky scenario of Figs. 8–10.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "foothold/core/angles.hpp"
#include "reproduction_run.hpp"

namespace foothold::experiments_detail {
namespace {

std::string comparisonLines(const std::vector<Comparison>& comparisons) {
  std::string text;
  for (const Comparison& c : comparisons) {
    if (!text.empty()) text += "; ";
    text += fmt::format("{} ({})", c.text(), toString(c.verdict));
  }
  return text;
}

Finding comparisonFinding(std::string id, std::string figure, std::string paper,
                          const EvaluationResult& result,
                          const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<Comparison> comparisons;
  std::vector<Verdict> verdicts;
  for (const auto& [better, worse] : pairs) {
    comparisons.push_back(compareConditions(result, better, worse));
    verdicts.push_back(comparisons.back().verdict);
  }
  Finding f;
  f.id = std::move(id);
  f.figure = std::move(figure);
  f.paper = std::move(paper);
  f.measured =
      fmt::format("accumulated slippage, paired over runs: {}", comparisonLines(comparisons));
  f.verdict = combineVerdicts(verdicts);
  f.rule =
      "paired runs: reproduced when the mean difference is negative with t <= -2 (n >= 2) and no "
      "more falls; partly when negative otherwise; all comparisons of a finding must hold";
  return f;
}

Finding ambiguityFinding(const std::optional<Ambiguity>& ambiguity) {
  Finding f;
  f.id = "fig4.ambiguous_samples";
  f.figure = "Figs. 4, 5";
  f.paper =
      "The raw point cloud is ambiguous: feet on cells with the same (K1, K2) slip by different "
      "amounts, so the samples are discretised into bin means before the fit (§V-B)";
  if (ambiguity) {
    f.measured = fmt::format(
        "primitive data, {} samples in {} non-empty (K1, K2) bins: {:.0f}% of the slip variance "
        "lies within bins (within-bin sd {:.3f}, sd of the bin means {:.3f})",
        ambiguity->samples, ambiguity->bins, 100.0 * ambiguity->within_share, ambiguity->within_sd,
        ambiguity->between_sd);
    f.verdict = ambiguity->within_share >= 0.25   ? Verdict::kReproduced
                : ambiguity->within_share >= 0.05 ? Verdict::kPartly
                                                  : Verdict::kNotReproduced;
  } else {
    f.measured = "the primitives-K1K2 surface could not be fitted";
  }
  f.rule = "reproduced when >= 25% of the slip variance is within bins, partly from 5%";
  return f;
}

void addFig7Findings(const ReproductionRun& run, std::vector<Finding>& findings) {
  const EvaluationResult& fig7_result = run.truth.evaluation;
  const LearnedSurface* best = run.best();
  const std::optional<Fig7PipelineResult>& sensor = run.sensor;
  findings.push_back(comparisonFinding(
      "fig7.primitives_beat_random_data", "Fig. 7",
      "Surfaces learned from the ground primitives give less slippage than those learned from "
      "random-terrain data",
      fig7_result, {{"primitives-K1K2", "random-K1K2"}, {"primitives-K1K2K3", "random-K1K2K3"}}));
  findings.push_back(comparisonFinding(
      "fig7.k3_helps", "Fig. 7",
      "With K1, K2 and K3 the results are slightly better than with K1 and K2 only", fig7_result,
      {{"random-K1K2K3", "random-K1K2"}, {"primitives-K1K2K3", "primitives-K1K2"}}));
  findings.push_back(comparisonFinding(
      "fig7.learned_beat_random", "Fig. 7",
      "Every learned variant gives less slippage than random footholds", fig7_result,
      {{"random-K1K2", "random"},
       {"random-K1K2K3", "random"},
       {"primitives-K1K2", "random"},
       {"primitives-K1K2K3", "random"}}));
  findings.push_back(comparisonFinding(
      "fig7.learned_beat_nominal", "Fig. 7 (extra)",
      "Learned footholds reduce slippage against nominal footholds on rough terrain (a "
      "requirement of this reproduction beyond the paper's comparison, which is with flat "
      "ground and random footholds)",
      fig7_result,
      {{"random-K1K2", "nominal"},
       {"random-K1K2K3", "nominal"},
       {"primitives-K1K2", "nominal"},
       {"primitives-K1K2K3", "nominal"}}));
  if (best != nullptr) {
    findings.push_back(comparisonFinding(
        "fig7.learned_vs_heuristic", "Fig. 7 (extra)",
        fmt::format("Not in the paper: the best learned surface ({}) against a hand-written expert "
                    "rule (the heuristic planner)",
                    best->variant.name),
        fig7_result, {{best->variant.name, "heuristic"}}));
    if (sensor) {
      findings.push_back(comparisonFinding(
          "fig7.sensor_map", "Fig. 7 (extra)",
          fmt::format("Not in the paper's Fig. 7 (which used the true map): with the planners "
                      "reading the structured-light sensor's CAS map, the best surface ({}) "
                      "still beats random and nominal footholds",
                      best->variant.name),
          sensor->evaluation, {{best->variant.name, "random"}, {best->variant.name, "nominal"}}));
    }
  }
}

void addRockyFindings(const ReproductionRun& run, std::vector<Finding>& findings) {
  const std::string& rocky_error = run.rocky_error;
  const std::optional<RockyScenarioResult>& rocky = run.rocky;
  if (!rocky_error.empty()) {
    Finding f;
    f.id = "fig9.rocky_scenario";
    f.figure = "Figs. 8-10";
    f.paper = "Without selection the robot falls on the rocky terrain; with it, it walks through";
    f.measured = fmt::format("no result: the simulation diverged ({})", rocky_error);
    f.verdict = Verdict::kNotReproduced;
    f.rule = "a scenario without a result cannot reproduce anything";
    findings.push_back(std::move(f));
  }
  if (rocky) {
    const WalkResult& n = rocky->nominal.result;
    const WalkResult& l = rocky->learned.result;
    const auto deg = degreesFromRadians;
    {
      Finding f;
      f.id = "fig9.nominal_falls";
      f.figure = "Figs. 9, 10";
      f.paper =
          "Without foothold selection the robot falls on the rocky terrain and ends heading -64° "
          "instead of the commanded 45°";
      f.measured = fmt::format(
          "nominal footholds: {}; final heading {:.1f}° (commanded {:.1f}°, error {:+.1f}°); "
          "largest orientation error {:.1f}°",
          n.fell ? fmt::format("fell at {:.1f} s", n.fall_time) : std::string("did not fall"),
          deg(n.final_heading), deg(n.commanded_heading), deg(n.heading_error),
          deg(n.max_orientation_error));
      const bool off = std::abs(n.heading_error) > radiansFromDegrees(20.0);
      f.verdict = n.fell && off   ? Verdict::kReproduced
                  : n.fell || off ? Verdict::kPartly
                                  : Verdict::kNotReproduced;
      f.rule =
          "reproduced when it falls and ends more than 20° off the commanded heading; partly "
          "for one of the two";
      findings.push_back(std::move(f));
    }
    {
      Finding f;
      f.id = "fig9.learned_walks_through";
      f.figure = "Figs. 9, 10";
      f.paper =
          "With foothold selection the robot does not fall, its path is smooth and the heading "
          "error at the end is only 5°";
      f.measured = fmt::format(
          "{}: {}; final heading {:.1f}° (error {:+.1f}°); largest orientation error {:.1f}° "
          "(nominal {:.1f}°); distance {:.2f} m",
          rocky->surface_name,
          l.fell ? fmt::format("fell at {:.1f} s", l.fall_time)
                 : std::string(l.completed ? "completed without falling" : "did not fall"),
          deg(l.final_heading), deg(l.heading_error), deg(l.max_orientation_error),
          deg(n.max_orientation_error), l.distance);
      f.verdict = l.fell ? Verdict::kNotReproduced
                  : std::abs(l.heading_error) <= radiansFromDegrees(10.0) && l.completed
                      ? Verdict::kReproduced
                      : Verdict::kPartly;
      f.rule =
          "reproduced when it completes the path without falling and ends within 10° of the "
          "commanded heading; partly when it does not fall but misses that; not reproduced "
          "when it falls";
      findings.push_back(std::move(f));
    }
    {
      double tallest = 0.0;
      for (const Rock& rock : rocky->terrain.rocks)
        tallest = std::max(tallest, rock.height);
      Finding f;
      f.id = "fig8.obstacles_stepped";
      f.figure = "Fig. 8";
      f.paper =
          "The map holds obstacles over 13 cm high; the robot passes by the highest rocks and "
          "steps on obstacles only 6.5 cm high";
      f.measured = fmt::format(
          "tallest rock {:.1f} cm; highest foothold with selection {:.1f} cm, without {:.1f} cm "
          "(the corridor along the path holds stones up to 6.5 cm by construction)",
          100.0 * tallest, 100.0 * rocky->learned.highest_foothold,
          100.0 * rocky->nominal.highest_foothold);
      f.verdict = tallest > 0.13 && rocky->learned.highest_foothold <= 0.07
                      ? Verdict::kReproduced
                      : (rocky->learned.highest_foothold <= 0.07 ? Verdict::kPartly
                                                                 : Verdict::kNotReproduced);
      f.rule =
          "reproduced when the map has rocks over 13 cm and no foothold with selection is "
          "above 7 cm";
      findings.push_back(std::move(f));
    }
  }
}

}  // namespace

std::vector<Finding> paperFindings(const ReproductionRun& run) {
  std::vector<Finding> findings;
  findings.push_back(ambiguityFinding(run.ambiguity));
  addFig7Findings(run, findings);
  addRockyFindings(run, findings);
  return findings;
}

}  // namespace foothold::experiments_detail
