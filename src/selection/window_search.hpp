// Steps shared by the planners (private to the selection module): checking a
// query, filling the feature window, the certainty and reachability tests,
// and the final argmin.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "foothold/selection/foothold_planner.hpp"

namespace foothold::detail {

/// Throws InputError unless the query is consistent (see FootholdPlanner::choose).
void checkQuery(const FootholdQuery& query);

/// Resizes `workspace` to `window` if needed, computes the features, sets
/// every score to NaN and every label to kNone.
void startSearch(const FootholdQuery& query, int window, SelectionWorkspace& workspace);
/// startSearch() without clearing scores and labels, for a planner that
/// writes every one of them.
void prepareSearch(const FootholdQuery& query, int window, SelectionWorkspace& workspace);
/// prepareSearch() with K1..K4 computed from `coefficient_heights`, which is
/// query.map or query.coefficient_map (checkQuery checks its geometry); the
/// window's heights stay query.map's.
void prepareSearch(const FootholdQuery& query, int window, SelectionWorkspace& workspace,
                   const HeightGrid& coefficient_heights);

/// Per-cell inputs of labelCells() (arrays of the window's size).
struct LabelInputs {
  const double* p;                ///< predicted slip P
  const double* k4;               ///< K4 [m]
  const double* z;                ///< height [m]
  const std::uint8_t* in_bounds;  ///< 1 inside the surface's training bounds
  double k;                       ///< weight of K4 in Q [1/m]
  double q_max;                   ///< Q threshold
};

/// What labelCells() found.
struct LabelCounts {
  int acceptable = 0;  ///< cells labelled kNone
  /// Least Q among them (+inf when there are none).
  double min_q = std::numeric_limits<double>::infinity();
};

/// The learned selector's tests without certainty grids, in one pass:
/// q[i] = P + k·K4 (NaN when unknown) and reason[i] = kUnknown,
/// kOutsideTrainingBounds, kQAboveMax or kNone, the first test failed. `q`
/// may be `in.p`. Compiled for several instruction sets, with the same
/// results on each.
[[nodiscard]] LabelCounts labelCells(const LabelInputs& in, std::size_t count, double* q,
                                     ExclusionReason* reason) noexcept;

/// Map cell of window entry `index`.
[[nodiscard]] inline CellIndex windowCell(const SelectionWorkspace& workspace, int index) noexcept {
  const int size = workspace.features.size;
  return workspace.features.mapCell(index / size, index % size);
}

/// The certainty tests of one query, for planners that test cell by cell.
class CertaintyTest {
 public:
  CertaintyTest(const FootholdQuery& query, const CertaintyParams& params) noexcept
      : map_(query.map.geometry()),
        certainty_(params.enabled ? query.certainty : nullptr),
        inferred_(params.enabled && params.exclude_inferred ? query.inferred : nullptr),
        min_certainty_(params.min_certainty) {}

  /// False when there is nothing to test.
  [[nodiscard]] bool active() const noexcept {
    return certainty_ != nullptr || inferred_ != nullptr;
  }
  /// kLowCertainty, kInferred, kUnknown (off the map) or kNone for `cell`.
  [[nodiscard]] ExclusionReason operator()(CellIndex cell) const noexcept {
    if (!map_.contains(cell)) return ExclusionReason::kUnknown;
    if (certainty_ != nullptr && !((*certainty_)(cell) >= min_certainty_)) {
      return ExclusionReason::kLowCertainty;
    }
    if (inferred_ != nullptr && (*inferred_)(cell) != 0) return ExclusionReason::kInferred;
    return ExclusionReason::kNone;
  }

 private:
  const GridGeometry& map_;
  const CertaintyGrid* certainty_;
  const Grid<std::uint8_t>* inferred_;
  double min_certainty_;
};

/// Labels, among cells still kNone, those failing the certainty tests.
void applyCertainty(const FootholdQuery& query, const CertaintyParams& params,
                    SelectionWorkspace& workspace) noexcept;

/// Labels, among cells still kNone, those the leg cannot reach.
void applyReachability(const FootholdQuery& query, SelectionWorkspace& workspace);

/// The choice for window entry `index` (or none for index < 0), counting the
/// acceptable cells.
[[nodiscard]] FootholdChoice makeChoice(const FootholdQuery& query,
                                        const SelectionWorkspace& workspace, int index) noexcept;
/// The same when the caller has counted the acceptable cells.
[[nodiscard]] FootholdChoice makeChoice(const FootholdQuery& query,
                                        const SelectionWorkspace& workspace, int index,
                                        int acceptable_cells) noexcept;

/// True when `candidate` beats `best` (score, then K4); best < 0 loses to anything.
[[nodiscard]] inline bool betterCell(const SelectionWorkspace& workspace, int candidate,
                                     int best) noexcept {
  if (best < 0) return true;
  const auto c = static_cast<std::size_t>(candidate);
  const auto b = static_cast<std::size_t>(best);
  const double q = workspace.q[c];
  const double q_best = workspace.q[b];
  return q < q_best || (q == q_best && workspace.features.k4[c] < workspace.features.k4[b]);
}

/// True when the query has a reachability predicate to apply.
[[nodiscard]] inline bool hasReachability(const FootholdQuery& query) noexcept {
  return query.reachable != nullptr && static_cast<bool>(*query.reachable);
}

/// Acceptable cell of least score (ties: smaller K4, then first), or −1.
[[nodiscard]] int argminScore(const SelectionWorkspace& workspace) noexcept;
/// The same when labelCells() has found the least score: only the cells
/// with that score are compared.
[[nodiscard]] int argminScore(const SelectionWorkspace& workspace,
                              const LabelCounts& counts) noexcept;

/// The end of a search without certainty grids, once workspace.q holds P:
/// labelCells() over the window (`in_bounds` as there), the reachability
/// test and the choice.
[[nodiscard]] FootholdChoice chooseByLabels(const FootholdQuery& query,
                                            SelectionWorkspace& workspace, double k, double q_max,
                                            const std::uint8_t* in_bounds);

}  // namespace foothold::detail
