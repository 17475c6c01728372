#include "foothold/selection/surface_planner.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "foothold/core/error.hpp"
#include "window_search.hpp"

namespace foothold {

void LearnedPlannerParams::validate() const {
  if (window < 1 || window % 2 == 0) {
    throw InputError("window must be an odd number of cells >= 1, got " + std::to_string(window));
  }
  if (!std::isfinite(k) || k < 0.0) {
    throw InputError("k must be finite and >= 0, got " + std::to_string(k));
  }
  if (std::isnan(q_max)) throw InputError("q_max must be a number (use +inf for no threshold)");
  certainty.validate();
}

SurfacePlanner::SurfacePlanner(std::shared_ptr<const DecisionSurface> surface,
                               const LearnedPlannerParams& params)
    : surface_(std::move(surface)), params_(params) {
  if (!surface_) throw InputError("foothold selector needs a decision surface");
  params_.validate();
}

FootholdChoice SurfacePlanner::choose(const FootholdQuery& query, SelectionWorkspace& workspace) {
  // Every score and label is written below, so the buffers need no clearing.
  // The surface's K1..K4 come from the coefficient heights when the query has
  // them (a sensor map's noise swamps K1; FootholdQuery::coefficient_map).
  detail::prepareSearch(query, params_.window, workspace, query.coefficientMap());
  const FeatureWindow& f = workspace.features;
  const std::size_t n = workspace.q.size();
  const detail::CertaintyTest certainty(query, params_.certainty);

  // P and the bounds test over the whole window in one call, then the tests.
  const std::array<const double*, kCoefficientCount> columns = {f.k1.data(), f.k2.data(),
                                                                f.k3.data(), f.k4.data()};
  double* q = workspace.q.data();
  std::uint8_t* in_bounds = workspace.scratch.data();
  surface_->evaluateColumns(columns, n, q, in_bounds);
  if (!certainty.active()) {
    return detail::chooseByLabels(query, workspace, params_.k, params_.q_max, in_bounds);
  }
  ExclusionReason* reason = workspace.exclusion.data();

  // With certainty grids: the tests in the documented order, cell by cell.
  // Q stays for every cell whose coefficients are known, even when a later
  // test excludes it, so that the assessment can be inspected.
  const double k = params_.k;
  const double q_max = params_.q_max;
  for (std::size_t i = 0; i < n; ++i) {
    q[i] += k * f.k4[i];
    if (std::isnan(q[i]) || std::isnan(f.z[i])) {
      reason[i] = ExclusionReason::kUnknown;
      q[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    reason[i] = certainty(detail::windowCell(workspace, static_cast<int>(i)));
    if (reason[i] != ExclusionReason::kNone) continue;
    if (in_bounds[i] == 0) {
      reason[i] = ExclusionReason::kOutsideTrainingBounds;
    } else if (q[i] > q_max) {
      reason[i] = ExclusionReason::kQAboveMax;
    }
  }
  detail::applyReachability(query, workspace);
  return detail::makeChoice(query, workspace, detail::argminScore(workspace));
}

}  // namespace foothold
