// Robot-centred elevation map with a certainty grid and the CAS filter.
//
// The map is what the sensor updates and the foothold selector reads: per
// cell an elevation h [m] and a certainty c (a small count, 0 = unknown), as
// in the Certainty Assisted Spatial filter of Ye & Borenstein (2004) that the
// paper uses (Belter et al. 2010, §IV-A). A measured point z in a cell:
//  - c = 0: h = z, c = 1;
//  - |z − h| within the consistency gate (gate_sigmas · σ + gate_margin, σ² =
//    sensor noise at that range² + pose position σ² + (range · pose angle σ)²):
//    h becomes the certainty-weighted mean (c·h + z)/(c + 1), c rises (capped);
//  - otherwise c falls by one, and when it reaches 0 the point replaces h (c = 1).
// After each scan a spatial pass visits the touched cells: a cell of low
// certainty whose height differs from the certainty-weighted median of its
// measured neighbours by more than a threshold is an artifact and takes the
// median; an unknown cell next to them with enough measured neighbours, which
// agree within fill_max_spread, is filled with the median and marked inferred
// (certainty stays 0, so inferred ⇔ height known ∧ certainty 0). A
// measurement in an inferred cell replaces the inferred value. With
// MapFilter::kNone the map keeps the plain running mean of all points per
// cell, without gate or spatial pass (for comparison).
//
// The map covers a window of rows × cols cells aligned to a world lattice
// (cell centres at lattice_anchor + (j·res, i·res) for integer i, j) and
// scrolls with the robot: moveTo() shifts the window by whole cells. Storage
// is a circular buffer (as grid_map's): a world cell lives at storage index
// (i mod rows, j mod cols), so a move only clears the rows and columns that
// wrap around and copies nothing. All buffers are allocated in the
// constructor; integrate() and moveTo() never allocate.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "foothold/grid/grid.hpp"
#include "foothold/mapping/height_smoothing.hpp"
#include "foothold/mapping/range_noise.hpp"

namespace foothold {

/// How measurements are fused into a cell.
enum class MapFilter {
  kNone,  ///< plain running mean of every point, no gate, no spatial pass
  kCas,   ///< CAS filter: gated certainty-weighted mean plus spatial pass
};

/// Parameters of the elevation map and its CAS filter; defaults are
/// configs/elevation_map.yaml. The noise and pose terms size the consistency gate.
struct ElevationMapParams {
  Eigen::Vector2d size{1.0, 1.0};  ///< window side lengths along x and y [m], > 0
  double resolution = 0.005;       ///< cell side [m], > 0 (not in YAML: set by the caller)
  MapFilter filter = MapFilter::kCas;
  int max_certainty = 15;              ///< certainty cap, 1..255 (kNone counts up to 255)
  RangeNoiseModel sensor_noise;        ///< noise of the sensor feeding the map
  double pose_sigma_position = 0.001;  ///< pose position uncertainty [m], ≥ 0
  double pose_sigma_angle = 0.0035;    ///< pose attitude uncertainty [rad], ≥ 0
  double gate_sigmas = 3.0;            ///< gate half-width in standard deviations, > 0
  double gate_margin = 0.0025;     ///< added to the gate: height spread inside one cell [m], ≥ 0
  int artifact_max_certainty = 2;  ///< cells with certainty ≤ this are checked, ≥ 1
  double artifact_threshold = 0.02;  ///< |h − median| above this is an artifact [m], > 0
  int neighbourhood_radius = 1;      ///< 1: 3×3 neighbourhood, 2: 5×5
  int median_min_neighbours = 4;     ///< measured neighbours needed to judge an artifact, ≥ 1
  int fill_min_neighbours = 5;       ///< measured neighbours needed to fill a hole, ≥ 1
  /// A hole is filled only where its measured neighbours agree: their height
  /// range (max − min) must not exceed this [m], > 0. Keeps a shadow beside a
  /// step from being filled with the top's height; +∞ fills regardless.
  double fill_max_spread = 0.02;
  /// What the heights the decision surfaces compute K1..K4 from get
  /// (OnlineTerrainMap::coefficientHeight; height_smoothing.hpp). The map's
  /// own estimates are never smoothed.
  CoefficientSmoothing coefficient_smoothing = CoefficientSmoothing::kBinomial3;

  /// Throws InputError naming the first parameter out of range.
  void validate() const;
  /// Window rows (along y) and columns (along x): size / resolution, rounded, ≥ 1.
  [[nodiscard]] int rows() const;
  [[nodiscard]] int cols() const;
};

/// What the map knows about one world cell.
struct MapCellState {
  double height;  ///< [m]; NaN when unknown or outside the window
  int certainty;  ///< 0 = unknown or inferred
  bool inferred;  ///< height filled from the neighbours, never measured
  [[nodiscard]] bool known() const noexcept { return !std::isnan(height); }
};

/// A world-aligned copy of the map on some GridGeometry.
struct MapSnapshot {
  HeightGrid height;            ///< [m], NaN where unknown
  CertaintyGrid certainty;      ///< 0 where unknown or inferred
  Grid<std::uint8_t> inferred;  ///< 1 where the height is inferred

  MapSnapshot() = default;
  /// All cells unknown on `geometry`.
  explicit MapSnapshot(const GridGeometry& geometry);
};

/// What one integrate() call did.
struct IntegrationStats {
  int points_used = 0;          ///< points that fell into the window
  int points_outside = 0;       ///< points outside the window or not finite
  int cells_touched = 0;        ///< distinct cells updated
  int artifacts_corrected = 0;  ///< cells set to their neighbours' median
  int holes_filled = 0;         ///< unknown cells inferred
};

/// The mutable map a sensor updates (the state half of the model/state split,
/// docs/architecture.md).
class ElevationMap {
 public:
  /// Window centred on the lattice cell nearest `centre` [m]; the lattice has a
  /// cell centre at `lattice_anchor` [m]. Throws InputError on bad parameters.
  ElevationMap(const ElevationMapParams& params, const Eigen::Vector2d& centre,
               const Eigen::Vector2d& lattice_anchor = Eigen::Vector2d::Zero());

  [[nodiscard]] const ElevationMapParams& params() const noexcept { return params_; }
  /// Geometry of the current window, world-aligned (changes with moveTo()).
  [[nodiscard]] GridGeometry windowGeometry() const noexcept;
  /// World position of the window's centre cell [m].
  [[nodiscard]] Eigen::Vector2d centre() const noexcept;

  /// Scrolls the window so that the cell containing `centre` [m] is its
  /// centre cell; cells that leave are forgotten, cells that enter are
  /// unknown. Returns true when the window moved. Throws InputError when
  /// `centre` is not finite or more than 10⁹ cells from the anchor.
  bool moveTo(const Eigen::Vector2d& centre);

  /// Fuses one scan: `points` are measured world points [m], `sensor_origin`
  /// the world position [m] of the camera they were measured from (their range
  /// sizes the gate). Points outside the window are ignored.
  IntegrationStats integrate(std::span<const Eigen::Vector3d> points,
                             const Eigen::Vector3d& sensor_origin);

  /// Fuses a foot contact: the robot's foot stands on the ground at
  /// `contact_point` [m], a height measurement far more precise than a range
  /// point, and of ground a trunk-mounted sensor seldom sees (under the
  /// robot). The cell containing the point takes its height at full
  /// certainty (max_certainty), replacing what the sensor said. The cells
  /// whose centres lie within `footprint_radius` [m] of it and whose height
  /// is unknown or inferred take the same height as inferred (certainty 0):
  /// the foot rested there, but not every point under it touched. Returns
  /// the cells written (0 when the point is outside the window). Throws
  /// InputError on a non-finite point or a negative or non-finite radius.
  int integrateContact(const Eigen::Vector3d& contact_point, double footprint_radius);
  /// State of the cell containing `xy` [m].
  [[nodiscard]] MapCellState at(const Eigen::Vector2d& xy) const noexcept;

  /// Overwrites `target` (its grids must share one geometry) with the map:
  /// each target cell takes the map cell containing its centre; NaN / 0 where
  /// that cell is unknown or outside the window.
  void snapshotInto(MapSnapshot& target) const;
  /// Like snapshotInto, but writes only the target cells whose map cell is
  /// known and leaves the others as they are: accumulates a map of an area
  /// larger than the window while it scrolls.
  void mergeKnownInto(MapSnapshot& target) const;
  /// Like mergeKnownInto, restricted to the target cells whose centres lie in
  /// `region` [m]: after a scan, the points' bounding box grown by the
  /// neighbourhood radius holds every cell the scan changed.
  void mergeKnownInto(MapSnapshot& target, const Eigen::AlignedBox2d& region) const;
  /// Snapshot on `geometry`.
  [[nodiscard]] MapSnapshot snapshot(const GridGeometry& geometry) const;
  /// Snapshot of the current window.
  [[nodiscard]] MapSnapshot snapshot() const { return snapshot(windowGeometry()); }

  /// Forgets every cell.
  void clear() noexcept;
  /// Totals of every integrate() since construction or clear().
  [[nodiscard]] const IntegrationStats& totals() const noexcept { return totals_; }

 private:
  struct Cell {
    double height;
    std::uint32_t stamp;  // scan number that last touched or examined the cell
    std::uint8_t certainty;
    std::uint8_t inferred;
  };
  struct Correction {
    std::uint32_t index;
    double height;
  };

  [[nodiscard]] bool localCell(double x, double y, int& row, int& col) const noexcept;
  [[nodiscard]] std::uint32_t storageIndex(int local_row, int local_col) const noexcept;
  void updateWindowOrigin() noexcept;
  void clearCells() noexcept;
  void clearStorageRow(int storage_row) noexcept;
  void clearStorageCol(int storage_col) noexcept;
  void fuse(Cell& cell, const Eigen::Vector3d& point,
            const Eigen::Vector3d& sensor_origin) noexcept;
  // Certainty-weighted median of the measured cells around local (row, col)
  // and their height range (max − min); false when fewer than `min_count`.
  bool neighbourMedian(int row, int col, int min_count, double& median,
                       double& spread) const noexcept;
  void spatialPass(IntegrationStats& stats) noexcept;
  template <typename Write>
  void forEachOverlap(const GridGeometry& target, const Eigen::AlignedBox2d& region,
                      Write&& write) const;

  ElevationMapParams params_;
  int rows_;
  int cols_;
  double inverse_resolution_;
  Eigen::Vector2d lattice_anchor_;
  std::int64_t first_row_ = 0;     // lattice row of window row 0
  std::int64_t first_col_ = 0;     // lattice column of window column 0
  int start_row_ = 0;              // storage row of window row 0
  int start_col_ = 0;              // storage column of window column 0
  Eigen::Vector2d window_origin_;  // centre of window cell (0, 0) [m]
  std::vector<Cell> cells_;
  std::vector<std::uint32_t> touched_;
  std::vector<Correction> corrections_;
  std::uint32_t scan_ = 0;
  IntegrationStats totals_;
};

}  // namespace foothold
