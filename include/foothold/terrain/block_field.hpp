// A block field: level ground strewn with flat-topped rectangular blocks, the
// terrain of sharp edges and small steps up and down.
//
// The ground is z = 0. Each block is a box with sides (along its own axes)
// uniform in [side_min, side_max], height uniform in [height_min,
// height_max], axis-aligned or — with probability rotated_fraction — turned
// by a yaw uniform in [0, 90°); its centre is uniform over the grid widened
// by side_max/2 on every side, so the edges are as covered as the middle. A
// cell is under a block when its centre lies strictly inside the rectangle.
// Blocks are added until the fraction of cells under at least one block
// reaches `coverage`; where blocks overlap the higher one wins (z = max), so
// every top is flat and every height is 0 or a block's height. Nothing is
// cleared: the ground around a start pose is the block field too. Every
// random number comes from one std::mt19937_64 seeded with `seed`; the same
// seed, geometry and parameters give a bit-identical grid.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Shape of the block field. Lengths in metres.
struct BlockFieldParams {
  double side_min = 0.04;         ///< shortest block side (> 0)
  double side_max = 0.15;         ///< longest block side, in [side_min, 1]
  double height_min = 0.01;       ///< lowest block (> 0)
  double height_max = 0.04;       ///< highest block, in [height_min, 0.5]
  double coverage = 0.45;         ///< fraction of cells under a block, in (0, 0.95]
  double rotated_fraction = 0.5;  ///< probability that a block is turned, in [0, 1]

  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// One placed block.
struct Block {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();     ///< [m]
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  ///< half sides along u, v [m]
  double yaw = 0.0;                                     ///< direction of u [rad]
  double height = 0.0;                                  ///< top above z = 0 [m]
};

/// The generated field.
struct BlockField {
  HeightGrid heights;
  std::vector<Block> blocks;  ///< in placement order
};

/// The block field over `geometry`. Throws InputError for bad parameters or
/// geometry, or when the coverage is not reached with a million blocks.
[[nodiscard]] BlockField generateBlockField(const GridGeometry& geometry,
                                            const BlockFieldParams& params, std::uint64_t seed);

}  // namespace foothold
