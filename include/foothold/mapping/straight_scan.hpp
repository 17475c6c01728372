// A simulated mapping run: the sensor carried along a straight line over a
// known terrain, every frame fused into a scrolling elevation map.
//
// This is what `foothold scan` runs and what the mapping tests and the
// benchmark use to check the map against the truth. The trunk moves at a
// constant walking speed from `start` to `end`, one sensor frame per frame
// period, at a constant height above the terrain's median height, heading
// along the path, level (no roll or pitch). The map is robot-centred (it
// scrolls with the trunk) and uses the terrain's resolution and cell lattice,
// so its cells are the terrain's cells; the known cells of the window are
// accumulated frame by frame into a snapshot on the terrain's geometry, so
// the result covers the whole path although the map itself forgets what
// scrolls out of its window.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "foothold/grid/grid.hpp"
#include "foothold/mapping/elevation_map.hpp"
#include "foothold/mapping/map_evaluation.hpp"
#include "foothold/mapping/structured_light_sensor.hpp"

namespace foothold {

/// How the trunk moves and how the run is judged.
struct StraightScanOptions {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< trunk path start [m]
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    ///< trunk path end [m], ≠ start
  /// Height of the trunk frame origin above the terrain's median height [m],
  /// (0, 1]. Not the robot module's trunk clearance: Ragno's 4 cm clearance plus
  /// half its 4 cm thickness gives the default.
  double trunk_height = 0.06;
  double speed = 0.05;     ///< walking speed [m/s], (0, 10]
  std::uint64_t seed = 1;  ///< seed of the sensor's noise and artifacts
  /// A cell counts as an artifact cell when an injected point in it is
  /// farther than this from the true height, and the artifact survives when
  /// the final map is still farther than this from the truth there [m], > 0.
  double artifact_tolerance = 0.01;

  /// Throws InputError naming the first option out of range.
  void validate() const;
};

/// Default path: along the terrain's centre row in +x, from 5 cm (at most a
/// tenth of the length) inside one end to the same distance inside the other.
[[nodiscard]] StraightScanOptions defaultStraightScan(const GridGeometry& terrain);

/// Numbers of one run (the summary `foothold scan` writes).
struct StraightScanSummary {
  MapErrorStats errors;                 ///< map vs truth over the known cells
  double known_fraction = 0.0;          ///< known cells among the swept ones (NaN if none swept)
  std::size_t swept_cells = 0;          ///< cells a projector ray lit in some frame
  std::size_t known_cells = 0;          ///< cells known in the final map (measured or inferred)
  std::size_t artifacts_injected = 0;   ///< spurious points the sensor produced
  std::size_t artifact_cells = 0;       ///< cells such a point put off by > tolerance
  std::size_t artifacts_surviving = 0;  ///< artifact cells still off by > tolerance at the end
  /// Survivors outside the swept cells: no real measurement ever fell there
  /// to contradict them (e.g. spots thrown ahead of the first stripe).
  std::size_t artifacts_surviving_unswept = 0;
  std::size_t holes_filled = 0;         ///< inferred cells in the final map
  std::size_t artifacts_corrected = 0;  ///< median corrections made by the spatial pass
  std::size_t frames = 0;
  std::size_t points = 0;    ///< measured points, artifacts included
  std::size_t occluded = 0;  ///< lit points the camera could not see
};

/// Everything a run produces, on the terrain's geometry.
struct StraightScanResult {
  MapSnapshot map;           ///< accumulated map
  Grid<std::uint8_t> swept;  ///< 1 where a projector ray lit the cell
  StraightScanSummary summary;
};

/// Runs the scan. `map_params.resolution` is replaced by the terrain's.
/// Throws InputError on bad options or an empty terrain.
[[nodiscard]] StraightScanResult runStraightScan(const HeightGrid& terrain,
                                                 const StructuredLightSensor& sensor,
                                                 ElevationMapParams map_params,
                                                 const StraightScanOptions& options);

}  // namespace foothold
