#include "foothold/selection/foothold_selector.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "foothold/core/error.hpp"
#include "window_search.hpp"

namespace foothold {

void SelectorParams::validate() const {
  if (window < 1 || window % 2 == 0) {
    throw InputError("window must be an odd number of cells >= 1, got " + std::to_string(window));
  }
  if (!std::isfinite(k) || k < 0.0) {
    throw InputError("k must be finite and >= 0, got " + std::to_string(k));
  }
  if (std::isnan(q_max)) throw InputError("q_max must be a number (use +inf for no threshold)");
  certainty.validate();
}

FootholdSelector::FootholdSelector(std::shared_ptr<const DecisionSurface> surface,
                                   const SelectorParams& params)
    : surface_(std::move(surface)), params_(params) {
  if (!surface_) throw InputError("foothold selector needs a decision surface");
  params_.validate();
}

FootholdChoice FootholdSelector::choose(const FootholdQuery& query, SelectionWorkspace& workspace) {
  detail::startSearch(query, params_.window, workspace);
  const FeatureWindow& f = workspace.features;
  const DecisionSurface& surface = *surface_;
  const std::size_t n = workspace.q.size();
  const detail::CertaintyTest certainty(query, params_.certainty);

  // P, the bounds test and Q over the whole window in simple loops, then the
  // tests cell by cell.
  const std::array<const double*, kMaxTerrainInputs> columns = {f.k1.data(), f.k2.data(),
                                                                f.k3.data(), f.k4.data()};
  double* q = workspace.q.data();
  std::uint8_t* in_bounds = workspace.scratch.data();
  surface.evaluateColumns(columns, n, q, in_bounds);
  const double k = params_.k;
  for (std::size_t i = 0; i < n; ++i)
    q[i] += k * f.k4[i];

  // The tests in the documented order. Q stays for every cell whose
  // coefficients are known, even when a later test excludes it, so that the
  // assessment can be inspected.
  ExclusionReason* reason = workspace.exclusion.data();
  const double q_max = params_.q_max;
  // Without a reachability test the argmin is taken in the same pass.
  const bool reachability = detail::hasReachability(query);
  int best = -1;
  int acceptable = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(q[i]) || std::isnan(f.z[i])) {
      reason[i] = ExclusionReason::kUnknown;
      q[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (certainty.active()) {
      reason[i] = certainty(detail::windowCell(workspace, static_cast<int>(i)));
      if (reason[i] != ExclusionReason::kNone) continue;
    }
    if (in_bounds[i] == 0) {
      reason[i] = ExclusionReason::kOutsideTrainingBounds;
    } else if (q[i] > q_max) {
      reason[i] = ExclusionReason::kQAboveMax;
    } else if (!reachability) {
      ++acceptable;
      if (detail::betterCell(workspace, static_cast<int>(i), best)) best = static_cast<int>(i);
    }
  }
  if (!reachability) return detail::makeChoice(query, workspace, best, acceptable);
  detail::applyReachability(query, workspace);
  return detail::makeChoice(query, workspace, detail::argminScore(workspace));
}

}  // namespace foothold
