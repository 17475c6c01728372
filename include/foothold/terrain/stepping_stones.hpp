// Stepping stones: flat-topped rectangular stones separated by narrow gaps,
// the ground where a foot has to land on a stone and not in between.
//
// The stones stand in columns along x. Column k is W_k wide and is separated
// from the next by a gap G_k; inside a column the stones follow each other
// along y with their own y-side and a y-gap in [gap_min, gap_max] between
// them, starting at a random offset so the y-gaps of neighbouring columns do
// not line up. Each stone is inset from its column's sides by up to δ =
// min((gap_max − gap_min)/4, (side_max − side_min)/2), so the stones of a
// column are not aligned either (a jittered grid). W_k ∈ [side_min + 2δ,
// side_max] and G_k ∈ [gap_min, gap_max − 2δ] are chosen so that every side
// of every stone lies in [side_min, side_max] and every gap between two
// facing stones in [gap_min, gap_max]. The columns and rows start outside
// the grid, so the stones fill it to its edges (the ground around a start
// pose is stones too).
//
// Stone tops are flat, at uniform random heights in [−top_amplitude,
// top_amplitude]; the gaps have a flat floor gap_depth below the mean top of
// the stones that hold at least one cell. A cell belongs to a stone when its
// centre lies in the stone's half-open rectangle [x0, x1) × [y0, y1), so a
// gap g wide holds ⌊g/r⌋ or ⌈g/r⌉ cells at resolution r. Every random number
// comes from one std::mt19937_64 seeded with `seed`: the same seed, geometry
// and parameters give a bit-identical terrain.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "foothold/grid/grid.hpp"

namespace foothold {

/// Shape of the stone field. Lengths in metres.
struct SteppingStonesParams {
  double side_min = 0.04;  ///< shortest side of a stone (> 0)
  double side_max = 0.08;  ///< longest side of a stone, in [side_min, 1]
  double gap_min = 0.01;   ///< narrowest gap between facing stones (> 0)
  double gap_max = 0.03;   ///< widest gap between facing stones, in [gap_min, 1]
  /// Depth of the gap floor below the mean stone top, in (top_amplitude, 1].
  double gap_depth = 0.04;
  /// Stone tops are uniform in [−top_amplitude, top_amplitude] around 0, in [0, 0.5].
  double top_amplitude = 0.015;

  /// Throws InputError naming the field when a value is out of range.
  void validate() const;
};

/// One stone: the half-open rectangle [low, high) and its top height.
struct SteppingStone {
  Eigen::Vector2d low = Eigen::Vector2d::Zero();   ///< (x0, y0) [m]
  Eigen::Vector2d high = Eigen::Vector2d::Zero();  ///< (x1, y1) [m]
  double top = 0.0;                                ///< [m]
};

/// The generated field.
struct SteppingStones {
  HeightGrid heights;
  std::vector<SteppingStone> stones;  ///< the stones that hold at least one cell
  double mean_top = 0.0;              ///< mean of their tops [m]
  double floor = 0.0;                 ///< height of the gap floor, mean_top − gap_depth [m]
};

/// Builds the field over `geometry`. Throws InputError for bad parameters or
/// geometry, or when a stone top would not stand above the gap floor (a grid
/// of very few stones whose mean top lies far from 0).
[[nodiscard]] SteppingStones generateSteppingStones(const GridGeometry& geometry,
                                                    const SteppingStonesParams& params,
                                                    std::uint64_t seed);

}  // namespace foothold
