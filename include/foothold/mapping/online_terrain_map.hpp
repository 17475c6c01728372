// The terrain map a walking robot keeps while it walks: the robot-centred,
// scrolling CAS elevation map (elevation_map.hpp) fed by range-sensor frames
// and foot contacts, and a world-aligned snapshot of an area (the route, the
// terrain patch) that the foothold selector reads.
//
// The snapshot accumulates: a cell keeps what the map last knew of it after
// the window has scrolled past. Beside its heights it keeps the heights the
// terrain coefficients are computed from, smoothed as the map's parameters
// say (coefficient_smoothing, height_smoothing.hpp: the 3 × 3 binomial mean
// by default), always from the unsmoothed heights, so a cell is smoothed
// once however often it is refreshed. Frames and contacts only mark the region
// they changed; refresh() merges that region into the snapshot, so a refresh
// costs the size of what changed, not of the area. The selector takes the
// height, certainty and inferred grids of the snapshot directly (a
// FootholdQuery, selection/foothold_planner.hpp): no copy per search.
//
// The mutable state of one robot's mapping; it does not allocate after
// construction.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>

#include "foothold/grid/grid.hpp"
#include "foothold/mapping/elevation_map.hpp"

namespace foothold {

class OnlineTerrainMap {
 public:
  /// A window of `params` (whose resolution is the window's) centred at
  /// `centre` [m], on the lattice of `area` (a window cell centre falls on
  /// `area.origin`), and an all-unknown snapshot of `area`. InputError on
  /// bad parameters or an empty area.
  OnlineTerrainMap(const ElevationMapParams& params, const GridGeometry& area,
                   const Eigen::Vector2d& centre);

  /// Scrolls the window to `robot_xy` [m], then fuses one frame: `points`
  /// measured in the world frame [m] from a camera at `camera_position` [m].
  IntegrationStats integrateFrame(std::span<const Eigen::Vector3d> points,
                                  const Eigen::Vector3d& camera_position,
                                  const Eigen::Vector2d& robot_xy);
  /// Fuses a foot standing on the ground at `contact_point` [m], over the
  /// foot's `footprint_radius` [m] (ElevationMap::integrateContact).
  int integrateFootContact(const Eigen::Vector3d& contact_point, double footprint_radius);

  /// Merges into the snapshot what the frames and contacts since the last
  /// refresh changed. Cheap when nothing did.
  void refresh();
  /// True when a frame or contact arrived since the last refresh.
  [[nodiscard]] bool stale() const noexcept { return !pending_.isEmpty(); }

  /// The snapshot, as of the last refresh(): height [m] (NaN = unknown),
  /// certainty (the CAS count, 0 = unknown or inferred) and the
  /// inferred mask; all on area().
  [[nodiscard]] const HeightGrid& height() const noexcept { return snapshot_.height; }
  [[nodiscard]] const CertaintyGrid& certainty() const noexcept { return snapshot_.certainty; }
  [[nodiscard]] const Grid<std::uint8_t>& inferred() const noexcept { return snapshot_.inferred; }
  [[nodiscard]] const GridGeometry& area() const noexcept { return snapshot_.height.geometry(); }
  /// The scrolling map itself.
  [[nodiscard]] const ElevationMap& window() const noexcept { return map_; }
  /// The heights a decision surface computes K1..K4 from
  /// (FootholdQuery::coefficient_map): height() smoothed as the parameters
  /// say, height() itself without smoothing [m].
  [[nodiscard]] const HeightGrid& coefficientHeight() const noexcept {
    return smoothing() ? smoothed_ : snapshot_.height;
  }

 private:
  void markChanged(const Eigen::AlignedBox2d& box);
  [[nodiscard]] bool smoothing() const noexcept {
    return map_.params().coefficient_smoothing != CoefficientSmoothing::kNone;
  }
  // The snapshot cells whose centres lie in `region`, grown by `margin` cells.
  [[nodiscard]] CellBlock cellsOf(const Eigen::AlignedBox2d& region, int margin) const;

  ElevationMap map_;
  MapSnapshot snapshot_;
  // The smoothed heights when the parameters ask for smoothing (else empty).
  HeightGrid smoothed_;
  // Where the map changed since the last refresh, grown by the reach of the
  // CAS spatial pass; empty when nothing changed.
  Eigen::AlignedBox2d pending_;
};

}  // namespace foothold
