// Learned foothold selection (Belter et al. 2010, eq. 9, §V-C and §VI;
// docs/selection.md).
//
// For each cell of the W × W window around the nominal foothold the selector
// computes Q = P(inputs) + k·K4 — P the decision surface's predicted slip, K4
// the distance to the nominal foothold [m] — and picks the acceptable cell of
// least Q (ties: nearer to the nominal foothold, then first in row-major
// order). A cell is excluded by the first of these tests it fails:
//   1. unknown: height or a needed coefficient (the surface's inputs, K4) is NaN;
//   2. low certainty, 3. inferred (only when the query has those grids and
//      certainty use is enabled);
//   4. outside the surface's training bounds (its properties are unknown);
//   5. Q above q_max;
//   6. unreachable by the leg (tested last: it may run inverse kinematics).
// When no cell passes, the result says so; raising or lowering the body and
// searching again is the controller's decision.
#pragma once

#include <limits>
#include <memory>

#include "foothold/learning/decision_surface.hpp"
#include "foothold/selection/foothold_planner.hpp"

namespace foothold {

/// Parameters of the learned selector.
struct LearnedPlannerParams {
  int window = 15;  ///< cells per side of the search window (odd); default 15 (7.5 cm at 5 mm)
  double k = 8.0;   ///< weight of K4 in Q [1/m]; default 8 (the paper's)
  /// Cells with Q above this are excluded; default +∞ (no threshold).
  double q_max = std::numeric_limits<double>::infinity();
  CertaintyParams certainty;

  /// InputError naming the value when out of range.
  void validate() const;
};

/// The learned planner: Q = P + k·K4 over the window, argmin over acceptable cells.
class SurfacePlanner final : public FootholdPlanner {
 public:
  /// Validates `params`; the surface is shared, never copied per call.
  SurfacePlanner(std::shared_ptr<const DecisionSurface> surface,
                 const LearnedPlannerParams& params = {});

  [[nodiscard]] std::string_view name() const noexcept override { return "learned"; }
  [[nodiscard]] int windowSize() const noexcept override { return params_.window; }
  FootholdChoice choose(const FootholdQuery& query, SelectionWorkspace& workspace) override;

  [[nodiscard]] const LearnedPlannerParams& params() const noexcept { return params_; }
  [[nodiscard]] const DecisionSurface& surface() const noexcept { return *surface_; }

 private:
  std::shared_ptr<const DecisionSurface> surface_;
  LearnedPlannerParams params_;
};

}  // namespace foothold
