// A bumpy slope: an inclined plane with small random bumps, the terrain where
// the robot walks uphill, downhill or across an incline.
//
// z(p) = −tan(inclination) · (p − anchor) · d + bumps(p) − amplitude/2, with
// d = (cos φ, sin φ) the downhill direction φ: the plane passes through z = 0
// at the anchor, and the bumps (a rough field, rough_terrain.hpp, of heights
// in [0, amplitude]) are centred on it. Heights below 0 are normal. Nothing
// is levelled: the ground around a start pose is the slope too. The bumps'
// draws come from one std::mt19937_64 seeded with `seed`; the same seed,
// geometry and parameters give a bit-identical grid.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "foothold/grid/grid.hpp"
#include "foothold/terrain/rough_terrain.hpp"

namespace foothold {

/// Shape and placement of the slope.
struct BumpySlopeParams {
  double inclination = 0.17;      ///< angle of the plane [rad], in [0, 1.2] (about 69°)
  double downhill_direction = 0;  ///< φ [rad], counter-clockwise from +x
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  ///< point of the plane at z = 0 [m]
  /// The bumps; unset = a plain plane.
  std::optional<RoughTerrainParams> bumps = RoughTerrainParams{.amplitude = 0.01};

  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// The slope over `geometry`. Throws InputError for bad parameters or geometry.
[[nodiscard]] HeightGrid generateBumpySlope(const GridGeometry& geometry,
                                            const BumpySlopeParams& params, std::uint64_t seed);

}  // namespace foothold
