#include "window_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "foothold/core/error.hpp"

namespace foothold::detail {

void checkQuery(const FootholdQuery& query) {
  if (query.map.empty()) throw InputError("foothold search on an empty map");
  if (!query.nominal_xy.allFinite()) throw InputError("nominal foothold must be finite");
  if (!query.foot_direction.allFinite() || query.foot_direction.norm() == 0.0) {
    throw InputError("foot direction must be finite and non-zero");
  }
  if (query.certainty != nullptr && !query.certainty->geometry().sameAs(query.map.geometry())) {
    throw InputError("the certainty grid's geometry differs from the elevation map's");
  }
  if (query.inferred != nullptr && !query.inferred->geometry().sameAs(query.map.geometry())) {
    throw InputError("the inferred-cell mask's geometry differs from the elevation map's");
  }
}

void startSearch(const FootholdQuery& query, int window, SelectionWorkspace& workspace) {
  checkQuery(query);
  if (workspace.size() != window || workspace.q.size() != workspace.features.z.size() ||
      workspace.exclusion.size() != workspace.features.z.size() ||
      workspace.scratch.size() != workspace.features.z.size()) {
    workspace.resize(window);
  }
  computeWindowCoefficients(query.map, query.nominal_xy, query.foot_direction, workspace.features);
  std::fill(workspace.q.begin(), workspace.q.end(), std::numeric_limits<double>::quiet_NaN());
  std::fill(workspace.exclusion.begin(), workspace.exclusion.end(), ExclusionReason::kNone);
}

void applyCertainty(const FootholdQuery& query, const CertaintyParams& params,
                    SelectionWorkspace& workspace) noexcept {
  const CertaintyTest test(query, params);
  if (!test.active()) return;
  const int n = static_cast<int>(workspace.exclusion.size());
  for (int i = 0; i < n; ++i) {
    ExclusionReason& reason = workspace.exclusion[static_cast<std::size_t>(i)];
    if (reason == ExclusionReason::kNone) reason = test(windowCell(workspace, i));
  }
}

void applyReachability(const FootholdQuery& query, SelectionWorkspace& workspace) {
  if (query.reachable == nullptr || !*query.reachable) return;
  const ReachabilityPredicate& reachable = *query.reachable;
  const GridGeometry& g = query.map.geometry();
  const int n = static_cast<int>(workspace.exclusion.size());
  for (int i = 0; i < n; ++i) {
    ExclusionReason& reason = workspace.exclusion[static_cast<std::size_t>(i)];
    if (reason != ExclusionReason::kNone) continue;
    const Eigen::Vector2d xy = cellCentre(g, windowCell(workspace, i));
    if (!reachable(
            Eigen::Vector3d(xy.x(), xy.y(), workspace.features.z[static_cast<std::size_t>(i)]))) {
      reason = ExclusionReason::kUnreachable;
    }
  }
}

FootholdChoice makeChoice(const FootholdQuery& query, const SelectionWorkspace& workspace,
                          int index) noexcept {
  const auto acceptable = static_cast<int>(
      std::count(workspace.exclusion.begin(), workspace.exclusion.end(), ExclusionReason::kNone));
  return makeChoice(query, workspace, index, acceptable);
}

FootholdChoice makeChoice(const FootholdQuery& query, const SelectionWorkspace& workspace,
                          int index, int acceptable_cells) noexcept {
  FootholdChoice choice;
  choice.acceptable_cells = acceptable_cells;
  if (index < 0) return choice;
  const auto i = static_cast<std::size_t>(index);
  choice.found = true;
  choice.window_index = index;
  choice.cell = windowCell(workspace, index);
  const Eigen::Vector2d xy = cellCentre(query.map.geometry(), choice.cell);
  choice.position = Eigen::Vector3d(xy.x(), xy.y(), workspace.features.z[i]);
  choice.q = workspace.q[i];
  return choice;
}

int argminScore(const SelectionWorkspace& workspace) noexcept {
  int best = -1;
  const int n = static_cast<int>(workspace.exclusion.size());
  for (int i = 0; i < n; ++i) {
    if (workspace.exclusion[static_cast<std::size_t>(i)] == ExclusionReason::kNone &&
        betterCell(workspace, i, best)) {
      best = i;
    }
  }
  return best;
}

}  // namespace foothold::detail
