// One planner against another on the terrain-family benchmark, scene by
// scene (docs/gauntlet.md, "Against the rule").
//
// Every planner of a benchmark walks the same scenes with the same noise, so
// two planners' walks pair up by scene, and the question "does this planner
// slip less than that one on this family?" has a paired answer: the ratio of
// their mean slips over the scenes both walked, the number of scenes on
// which it slipped less, and a 95 % percentile-bootstrap interval of the
// ratio from resampling the scenes (Efron & Tibshirani 1993). With ten
// scenes a ratio of 1.05 may well be 1; the interval says so. The mean of
// the ratios over the families, the benchmark's headline, gets an interval
// from resampling every family's scenes at once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/experiments/gauntlet.hpp"

namespace foothold {

/// The planner report.md compares the others with: the hand-written rule.
inline constexpr std::string_view kGauntletReferencePlanner = "heuristic";

/// A planner against the reference on one family.
struct GauntletComparison {
  TerrainFamily family = TerrainFamily::kRough;
  std::string planner;
  /// Scenes on which both walks measured slip (a start failure or a
  /// divergence has none; a fall counts with its stances before the fall).
  int pairs = 0;
  int lower = 0;  ///< of them, scenes where the planner's walk slipped less
  /// Mean slip over the pairs, the planner's over the reference's; NaN
  /// without pairs.
  double ratio = std::numeric_limits<double>::quiet_NaN();
  /// 95 % percentile-bootstrap interval of `ratio` over the pairs.
  double ratio_low = std::numeric_limits<double>::quiet_NaN();
  double ratio_high = std::numeric_limits<double>::quiet_NaN();
};

/// A planner against the reference over every family with pairs.
struct GauntletMeanRatio {
  std::string planner;
  int families = 0;  ///< families with at least one pair
  /// The arithmetic mean of the families' ratios, and its 95 % interval.
  double mean_ratio = std::numeric_limits<double>::quiet_NaN();
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
};

/// Every other planner against `reference`.
struct GauntletComparisons {
  std::string reference;
  std::vector<GauntletComparison> families;  ///< family-major, then planner
  std::vector<GauntletMeanRatio> means;      ///< in the result's planner order
};

/// How the intervals are drawn.
struct GauntletBootstrapOptions {
  int resamples = 2000;  ///< ≥ 100
  std::uint64_t seed = 1;
};

/// Compares every planner of `result` other than `reference` with it.
/// Empty comparisons when `reference` is not one of the result's planners.
/// InputError when the options are out of range. Deterministic: the same
/// result and options give the same intervals.
[[nodiscard]] GauntletComparisons compareGauntletPlanners(
    const GauntletResult& result, std::string_view reference,
    const GauntletBootstrapOptions& options = {});

/// Writes the comparisons as CSV atomically: family, planner, reference,
/// scenes, lower, ratio, ratio_low, ratio_high; the means over the families
/// last, as family `mean` (scenes = the number of families, lower empty).
void writeGauntletComparisons(const GauntletComparisons& comparisons,
                              const std::filesystem::path& path);

/// The comparisons as a Markdown section under a heading of `heading_level`
/// (2: "## Against heuristic"); empty when there are none.
[[nodiscard]] std::string gauntletComparisonMarkdown(const GauntletComparisons& comparisons,
                                                     int heading_level = 2);

}  // namespace foothold
