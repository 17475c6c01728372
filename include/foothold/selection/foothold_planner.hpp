// The common interface of foothold planners: learned selection and baselines.
//
// A planner looks at a W × W window of map cells around the nominal foothold
// a flat-ground gait would use, labels every cell (score and exclusion
// reason) and picks one. The learned SurfacePlanner (surface_planner.hpp)
// and the baselines (nominal, random, heuristic) share this interface so the
// experiments can swap them.
//
// Model/Data split: a planner holds its parameters (and, for random, its
// generator); all per-call buffers live in a SelectionWorkspace the caller
// owns and reuses, so after the first call with a given window size nothing
// allocates — a controller can call choose() every step.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <string_view>
#include <vector>

#include "foothold/features/terrain_coefficients.hpp"
#include "foothold/grid/grid.hpp"
#include "foothold/selection/exclusion_reason.hpp"

namespace foothold {

/// True when the leg can put its foot at `foot_world` (x, y, z in the map
/// frame) [m]. The robot module supplies one from inverse kinematics.
using ReachabilityPredicate = std::function<bool(const Eigen::Vector3d& foot_world)>;

/// What a planner needs for one search.
struct FootholdQuery {
  const HeightGrid& map;       ///< elevation map [m], NaN = unknown
  Eigen::Vector2d nominal_xy;  ///< nominal foothold in the map frame [m]
  /// Foot motion at touch-down in the map frame (K3); any length > 0.
  Eigen::Vector3d foot_direction = Eigen::Vector3d(0.0, 0.0, -1.0);
  /// Optional certainty per map cell (same geometry as map; CAS count, 0 = unknown).
  const CertaintyGrid* certainty = nullptr;
  /// Optional mask of cells whose height the map filter inferred (non-zero = inferred).
  const Grid<std::uint8_t>* inferred = nullptr;
  /// Optional reachability test; nullptr = every cell is reachable.
  const ReachabilityPredicate* reachable = nullptr;
  /// Optional heights (same geometry as map) from which the decision-surface
  /// planner (SurfacePlanner) computes its K1..K4: a sensor map smoothed
  /// against its noise, which swamps K1 (OnlineTerrainMap::coefficientHeight,
  /// docs/mapping.md); nullptr = map. Everything else reads map itself: the
  /// foothold's height, the reachability and support tests, the heuristic's
  /// geometry and the descriptor model's descriptors.
  const HeightGrid* coefficient_map = nullptr;

  /// coefficient_map, or map when there is none.
  [[nodiscard]] const HeightGrid& coefficientMap() const noexcept {
    return coefficient_map != nullptr ? *coefficient_map : map;
  }
};

/// How planners that honour the map's certainty use it.
struct CertaintyParams {
  /// Use the certainty grid and the inferred mask when the query has them (default on).
  bool enabled = true;
  /// Cells with certainty below this are excluded (default 2: measured
  /// consistently at least twice).
  double min_certainty = 2.0;
  /// Cells flagged in the inferred mask are excluded (default on).
  bool exclude_inferred = true;

  /// InputError naming the value when out of range.
  void validate() const;
};

/// Buffers of one search, row-major over the window: entry r·W + c is map
/// cell (features.first.row + r, features.first.col + c).
struct SelectionWorkspace {
  FeatureWindow features;  ///< z and K1..K4 of every window cell
  /// The planner's score of each cell (lower is better; NaN where it has
  /// none): Q = P + k·K4 for the learned selector, K4 [m] for the heuristic,
  /// NaN for nominal and random.
  std::vector<double> q;
  std::vector<ExclusionReason> exclusion;  ///< first failed test, kNone if acceptable
  std::vector<std::uint8_t> scratch;       ///< per-cell flags a planner may use internally

  /// Sizes every buffer for a `cells_per_side` window (odd; InputError otherwise).
  void resize(int cells_per_side);
  /// Cells per side (0 before resize).
  [[nodiscard]] int size() const noexcept { return features.size; }
};

/// The outcome of one search; "nothing acceptable" is found == false.
struct FootholdChoice {
  bool found = false;
  CellIndex cell;         ///< chosen map cell
  int window_index = -1;  ///< its entry in the workspace buffers
  /// Cell centre x, y and the cell's height z [m].
  Eigen::Vector3d position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double q = std::numeric_limits<double>::quiet_NaN();  ///< its score
  int acceptable_cells = 0;                             ///< cells labelled kNone
};

/// A strategy that picks a foothold in the window around the nominal one.
class FootholdPlanner {
 public:
  virtual ~FootholdPlanner() = default;

  /// Short name: "learned", "nominal", "random", "heuristic".
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  /// Cells per side of the search window.
  [[nodiscard]] virtual int windowSize() const noexcept = 0;
  /// Labels every cell of the window into `workspace` (resized to
  /// windowSize() if it differs — the only allocation) and returns the choice.
  /// InputError on an inconsistent query (certainty or inferred grid of
  /// another geometry, non-finite nominal or foot direction, empty map).
  virtual FootholdChoice choose(const FootholdQuery& query, SelectionWorkspace& workspace) = 0;
};

}  // namespace foothold
