#include "foothold/terrain/stepping_stones.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "portable_random.hpp"

namespace foothold {
namespace {

using portable_random::uniform;

void requireLength(double value, double high, const char* what) {
  if (!std::isfinite(value) || value <= 0.0 || value > high) {
    throw InputError(std::string("stepping stones: ") + what + " must be in (0, " +
                     formatNumber(high) + "] m, got " + formatNumber(value));
  }
}

// Index range of the cells whose centre coordinate c = origin + k·r lies in
// [low, high), clipped to [0, count − 1]; empty when first > last.
struct CellRange {
  int first = 0;
  int last = -1;
};

CellRange cellsIn(double low, double high, double origin, double resolution, int count) {
  CellRange range;
  range.first = std::max(0, static_cast<int>(std::floor((low - origin) / resolution)));
  range.last = std::min(count - 1, static_cast<int>(std::ceil((high - origin) / resolution)));
  // The estimate may be one cell too wide; the exact test is on the centre.
  while (range.first <= range.last && origin + range.first * resolution < low)
    ++range.first;
  while (range.last >= range.first && origin + range.last * resolution >= high)
    --range.last;
  return range;
}

}  // namespace

void SteppingStonesParams::validate() const {
  requireLength(side_min, 1.0, "side min");
  requireLength(side_max, 1.0, "side max");
  if (side_max < side_min) {
    throw InputError("stepping stones: side max " + formatNumber(side_max) +
                     " m is below side min " + formatNumber(side_min) + " m");
  }
  requireLength(gap_min, 1.0, "gap min");
  requireLength(gap_max, 1.0, "gap max");
  if (gap_max < gap_min) {
    throw InputError("stepping stones: gap max " + formatNumber(gap_max) + " m is below gap min " +
                     formatNumber(gap_min) + " m");
  }
  if (!std::isfinite(top_amplitude) || top_amplitude < 0.0 || top_amplitude > 0.5) {
    throw InputError("stepping stones: top amplitude must be in [0, 0.5] m, got " +
                     formatNumber(top_amplitude));
  }
  if (!std::isfinite(gap_depth) || gap_depth <= top_amplitude || gap_depth > 1.0) {
    throw InputError("stepping stones: gap depth must be in (top amplitude, 1] m, got " +
                     formatNumber(gap_depth) + " (top amplitude " + formatNumber(top_amplitude) +
                     " m)");
  }
}

SteppingStones generateSteppingStones(const GridGeometry& geometry,
                                      const SteppingStonesParams& params, std::uint64_t seed) {
  params.validate();
  geometry.validate();
  const double r = geometry.resolution;
  const Eigen::Vector2d low = geometry.origin;
  const Eigen::Vector2d high =
      geometry.origin + r * Eigen::Vector2d(geometry.cols - 1, geometry.rows - 1);
  const double pitch = params.side_min + params.gap_min;
  if ((high.x() - low.x()) / pitch * ((high.y() - low.y()) / pitch) >
      static_cast<double>(kMaxGridCells)) {
    throw InputError("stepping stones: stones of " + formatNumber(params.side_min) +
                     " m with gaps of " + formatNumber(params.gap_min) +
                     " m are too many for this grid");
  }

  // The inset δ keeps every facing gap and every side inside its range.
  const double inset =
      std::min(0.25 * (params.gap_max - params.gap_min), 0.5 * (params.side_max - params.side_min));
  const double lead = params.side_max + params.gap_max;

  std::mt19937_64 rng(seed);
  std::vector<SteppingStone> candidates;
  for (double x = low.x() - uniform(rng, 0.0, lead); x <= high.x();) {
    const double width = uniform(rng, params.side_min + 2.0 * inset, params.side_max);
    const double gap = uniform(rng, params.gap_min, params.gap_max - 2.0 * inset);
    for (double y = low.y() - uniform(rng, 0.0, lead); y <= high.y();) {
      const double side = uniform(rng, params.side_min, params.side_max);
      SteppingStone stone;
      stone.low = {x + uniform(rng, 0.0, inset), y};
      stone.high = {x + width - uniform(rng, 0.0, inset), y + side};
      stone.top = uniform(rng, -params.top_amplitude, params.top_amplitude);
      candidates.push_back(stone);
      y += side + uniform(rng, params.gap_min, params.gap_max);
    }
    x += width + gap;
  }

  // Which stone owns each cell (−1 = gap); stones never overlap.
  std::vector<int> owner(geometry.cellCount(), -1);
  SteppingStones field;
  double top_sum = 0.0;
  for (const SteppingStone& stone : candidates) {
    const CellRange cols = cellsIn(stone.low.x(), stone.high.x(), low.x(), r, geometry.cols);
    const CellRange rows = cellsIn(stone.low.y(), stone.high.y(), low.y(), r, geometry.rows);
    if (cols.first > cols.last || rows.first > rows.last) continue;
    const int index = static_cast<int>(field.stones.size());
    for (int i = rows.first; i <= rows.last; ++i) {
      for (int j = cols.first; j <= cols.last; ++j) {
        owner[static_cast<std::size_t>(i) * geometry.cols + j] = index;
      }
    }
    field.stones.push_back(stone);
    top_sum += stone.top;
  }

  field.mean_top = field.stones.empty() ? 0.0 : top_sum / static_cast<double>(field.stones.size());
  field.floor = field.mean_top - params.gap_depth;
  for (const SteppingStone& stone : field.stones) {
    if (stone.top <= field.floor) {
      throw InputError("stepping stones: a stone top at " + formatNumber(stone.top) +
                       " m does not stand above the gap floor at " + formatNumber(field.floor) +
                       " m (too few stones for their mean to lie near 0)");
    }
  }
  field.heights = HeightGrid(geometry, field.floor);
  for (std::size_t k = 0; k < owner.size(); ++k) {
    if (owner[k] >= 0) field.heights.values()[k] = field.stones[owner[k]].top;
  }
  return field;
}

}  // namespace foothold
