#include "window_search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "foothold/core/error.hpp"

#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define FOOTHOLD_SELECTION_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define FOOTHOLD_SELECTION_CLONES
#endif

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
  if (query.coefficient_map != nullptr &&
      !query.coefficient_map->geometry().sameAs(query.map.geometry())) {
    throw InputError("the coefficient heights' geometry differs from the elevation map's");
  }
}

void startSearch(const FootholdQuery& query, int window, SelectionWorkspace& workspace) {
  prepareSearch(query, window, workspace);
  std::fill(workspace.q.begin(), workspace.q.end(), std::numeric_limits<double>::quiet_NaN());
  std::fill(workspace.exclusion.begin(), workspace.exclusion.end(), ExclusionReason::kNone);
}

void prepareSearch(const FootholdQuery& query, int window, SelectionWorkspace& workspace) {
  prepareSearch(query, window, workspace, query.map);
}

void prepareSearch(const FootholdQuery& query, int window, SelectionWorkspace& workspace,
                   const HeightGrid& coefficient_heights) {
  checkQuery(query);
  if (workspace.size() != window || workspace.q.size() != workspace.features.z.size() ||
      workspace.exclusion.size() != workspace.features.z.size() ||
      workspace.scratch.size() != workspace.features.z.size()) {
    workspace.resize(window);
  }
  FeatureWindow& f = workspace.features;
  computeWindowCoefficients(coefficient_heights, query.nominal_xy, query.foot_direction, f);
  if (&coefficient_heights == &query.map) return;
  // Only the coefficients read the smoothed heights: a foothold stands at the
  // map's own height.
  const HeightGrid& map = query.map;
  for (int r = 0; r < f.size; ++r) {
    for (int c = 0; c < f.size; ++c) {
      const CellIndex cell = f.mapCell(r, c);
      f.z[static_cast<std::size_t>(r * f.size + c)] =
          map.geometry().contains(cell) ? map(cell) : std::numeric_limits<double>::quiet_NaN();
    }
  }
}

// Branch-free so that the compiler can vectorise it; the clones perform the
// same IEEE operations (no FMA: -ffp-contract=off), so Q does not depend on
// the machine. The least Q is found as the least of an integer key that
// orders non-NaN doubles as they compare (with −0 = +0), because a minimum
// of doubles may not be vectorised (its result depends on the order for ±0).
FOOTHOLD_SELECTION_CLONES
LabelCounts labelCells(const LabelInputs& in, std::size_t count, double* q,
                       ExclusionReason* reason) noexcept {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr std::int64_t kMagnitude = std::numeric_limits<std::int64_t>::max();
  const double* p = in.p;
  const double* k4 = in.k4;
  const double* z = in.z;
  const std::uint8_t* in_bounds = in.in_bounds;
  const double k = in.k;
  const double q_max = in.q_max;
  // 64-bit flags and counts, the width of the doubles, and selects written
  // as bit operations: GCC vectorises the loop in that form only.
  std::int64_t acceptable = 0;
  std::int64_t min_key = kMagnitude;
  for (std::size_t i = 0; i < count; ++i) {
    const double qi = p[i] + k * k4[i];
    const double zi = z[i];
    const std::int64_t unknown = (qi != qi) | (zi != zi);  // NaN
    const std::int64_t outside = in_bounds[i] == 0;
    const std::int64_t above = qi > q_max;
    const std::int64_t ok = 1 - (unknown | outside | above);
    q[i] = unknown != 0 ? kNaN : qi;
    std::int64_t r = above != 0 ? static_cast<std::int64_t>(ExclusionReason::kQAboveMax) : 0;
    r = outside != 0 ? static_cast<std::int64_t>(ExclusionReason::kOutsideTrainingBounds) : r;
    r = unknown != 0 ? static_cast<std::int64_t>(ExclusionReason::kUnknown) : r;
    reason[i] = static_cast<ExclusionReason>(r);
    acceptable += ok;
    // qi + 0.0 turns −0 into +0; flipping the magnitude bits of negative
    // values makes signed integer order match the order of the doubles.
    // Cells not acceptable get the largest key.
    const auto bits = std::bit_cast<std::int64_t>(qi + 0.0);
    const std::int64_t ordered = bits ^ ((bits >> 63) & kMagnitude);
    const std::int64_t key = ordered ^ ((ordered ^ kMagnitude) & (ok - 1));
    min_key = key < min_key ? key : min_key;
  }
  const std::int64_t min_bits = min_key ^ ((min_key >> 63) & kMagnitude);
  return {static_cast<int>(acceptable), acceptable > 0 ? std::bit_cast<double>(min_bits)
                                                       : std::numeric_limits<double>::infinity()};
}

FootholdChoice chooseByLabels(const FootholdQuery& query, SelectionWorkspace& workspace, double k,
                              double q_max, const std::uint8_t* in_bounds) {
  // One branch-free pass labels every cell and finds the least Q, a second
  // the tie-break (see labelCells).
  double* q = workspace.q.data();
  const FeatureWindow& f = workspace.features;
  const LabelCounts counts = labelCells(
      {.p = q, .k4 = f.k4.data(), .z = f.z.data(), .in_bounds = in_bounds, .k = k, .q_max = q_max},
      workspace.q.size(), q, workspace.exclusion.data());
  if (!hasReachability(query)) {
    return makeChoice(query, workspace, argminScore(workspace, counts), counts.acceptable);
  }
  applyReachability(query, workspace);
  return makeChoice(query, workspace, argminScore(workspace));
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

FOOTHOLD_SELECTION_CLONES
int argminScore(const SelectionWorkspace& workspace, const LabelCounts& counts) noexcept {
  if (counts.acceptable == 0) return -1;
  // Usually one cell has the least Q, and then it is the acceptable one
  // labelCells() found (a cell of larger Q is excluded for Q, of equal Q only
  // for its bounds). A vectorisable pass over the scores alone counts the
  // cells of that Q and finds the first (selects as bit operations, as in
  // labelCells).
  constexpr std::int64_t kNoCell = std::numeric_limits<std::int64_t>::max();
  const double* q = workspace.q.data();
  const ExclusionReason* reason = workspace.exclusion.data();
  const auto n = static_cast<std::int64_t>(workspace.exclusion.size());
  const double min_q = counts.min_q;
  std::int64_t ties = 0;
  std::int64_t first = kNoCell;
  for (std::int64_t i = 0; i < n; ++i) {
    const auto equal = static_cast<std::int64_t>(q[i] == min_q);
    ties += equal;
    const std::int64_t key = i ^ ((i ^ kNoCell) & (equal - 1));
    first = key < first ? key : first;
  }
  if (ties == 1) return static_cast<int>(first);
  // Among the cells of least Q, the first of least K4: what the sequential
  // scan of argminScore(workspace) picks, since neither Q nor K4 of an
  // acceptable cell is NaN.
  int best = -1;
  for (std::int64_t i = first; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    if (q[s] == min_q && reason[s] == ExclusionReason::kNone &&
        (best < 0 ||
         workspace.features.k4[s] < workspace.features.k4[static_cast<std::size_t>(best)])) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace foothold::detail
