// Baseline foothold planners for the experiments (the comparisons of the
// paper's Fig. 7, Belter et al. 2010, §VI).
//
// The learned selector is compared against:
//  - nominal: the flat-ground gait's foothold, whatever the terrain (no selection);
//  - random: a uniformly random reachable cell of known height, from a seeded
//    generator (the paper's "random footholds");
//  - heuristic: a hand-written expert rule in the spirit of the LittleDog
//    terrain scorer the paper cites [12] — reject holes, slopes above a
//    limit, and cells near a top edge or the base of a cliff; choose the
//    nearest remaining cell — so that learning is measured against an expert
//    rule, not only against chance.
// All share FootholdPlanner and SelectionWorkspace (foothold_planner.hpp).
#pragma once

#include <cstdint>
#include <random>

#include "foothold/selection/foothold_planner.hpp"

namespace foothold {

/// Always the cell containing the nominal foothold. It applies no test
/// except that the cell lies on the map (found == false otherwise); every
/// other cell is labelled kNotNominal, scores are NaN.
class NominalPlanner final : public FootholdPlanner {
 public:
  /// `window`: cells per side of the labelled window (odd, default 15).
  explicit NominalPlanner(int window = 15);
  [[nodiscard]] std::string_view name() const noexcept override { return "nominal"; }
  [[nodiscard]] int windowSize() const noexcept override { return window_; }
  FootholdChoice choose(const FootholdQuery& query, SelectionWorkspace& workspace) override;

 private:
  int window_;
};

/// Parameters of the random planner.
struct RandomPlannerParams {
  int window = 15;  ///< cells per side (odd); default 15
  CertaintyParams certainty;

  void validate() const;
};

/// A uniformly random cell among those of known height that pass the
/// certainty tests (when given) and the reachability test. Scores are NaN.
/// The sequence of choices is a pure function of the seed (a 64-bit
/// Mersenne Twister with an unbiased bounded draw, the same on every platform).
class RandomPlanner final : public FootholdPlanner {
 public:
  RandomPlanner(const RandomPlannerParams& params, std::uint64_t seed);
  [[nodiscard]] std::string_view name() const noexcept override { return "random"; }
  [[nodiscard]] int windowSize() const noexcept override { return params_.window; }
  FootholdChoice choose(const FootholdQuery& query, SelectionWorkspace& workspace) override;

 private:
  RandomPlannerParams params_;
  std::mt19937_64 rng_;
};

/// Thresholds of the heuristic rule (defaults suit 5 mm cells and a foot of ~1 cm).
struct HeuristicParams {
  int window = 15;  ///< cells per side (odd); default 15
  /// Largest slope of the least-squares plane through the 3 × 3
  /// neighbourhood [rad]; default 0.35 (20°).
  double max_slope = 0.35;
  /// A cell is "near an edge" when a map cell within this horizontal radius
  /// [m] differs in height by more than edge_height; default 0.015 (3 cells).
  double edge_radius = 0.015;
  /// Height difference that makes a top edge (neighbour lower) or a cliff
  /// base (neighbour higher) [m]; default 0.01.
  double edge_height = 0.01;
  /// A cell is in a hole when along each of +x, −x, +y and −y some map cell
  /// within hole_radius [m] is higher by more than hole_depth [m] (it is
  /// walled in on all four sides); defaults 0.03 (6 cells) and 0.005.
  double hole_radius = 0.03;
  double hole_depth = 0.005;
  CertaintyParams certainty;

  void validate() const;
};

/// Expert rule: excludes (in this order) unknown, low-certainty and inferred
/// cells, holes, steep slopes, cells near a top edge, cells near a cliff
/// base, unreachable cells; chooses the remaining cell nearest to the nominal
/// foothold. Its score is K4 [m].
class HeuristicPlanner final : public FootholdPlanner {
 public:
  explicit HeuristicPlanner(const HeuristicParams& params = {});
  [[nodiscard]] std::string_view name() const noexcept override { return "heuristic"; }
  [[nodiscard]] int windowSize() const noexcept override { return params_.window; }
  FootholdChoice choose(const FootholdQuery& query, SelectionWorkspace& workspace) override;

 private:
  HeuristicParams params_;
};

}  // namespace foothold
