// A straight flight of stairs: level ground, `steps` steps of equal rise and
// tread, and a level top landing.
//
// In the frame of the flight (u along the ascent `yaw`, origin at the middle of
// the flight) the first riser stands at u0 = −steps·tread/2 and the height is
// z = rise · clamp(⌊(u − u0)/tread⌋ + 1, 0, steps): 0 before the first riser,
// steps·rise beyond the last one. A point on a riser (within 1e-9 m) belongs to
// the higher step.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Shape and placement of the flight.
struct StairsParams {
  double rise = 0.03;   ///< height of one step [m], in (0, 0.5]
  double tread = 0.10;  ///< depth of one step along the ascent [m] (> 0)
  int steps = 5;        ///< number of steps, in [1, 1000]
  double yaw = 0.0;     ///< ascent direction [rad], counter-clockwise from +x
  /// Middle of the flight [m]; unset = the centre of the grid.
  std::optional<Eigen::Vector2d> centre;

  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// The flight over `geometry`. Throws InputError for bad parameters or geometry.
[[nodiscard]] HeightGrid generateStairsTerrain(const GridGeometry& geometry,
                                               const StairsParams& params);

}  // namespace foothold
