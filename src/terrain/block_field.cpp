#include "foothold/terrain/block_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "cell_shapes.hpp"
#include "foothold/core/csv_table.hpp"
#include "foothold/core/error.hpp"
#include "portable_random.hpp"

namespace foothold {
namespace {

using portable_random::uniform;
using portable_random::uniform01;

constexpr int kMaxBlocks = 1000000;

void requireInRange(double value, double low_open, double high, const char* what) {
  if (!std::isfinite(value) || value <= low_open || value > high) {
    throw InputError(std::string("block field: ") + what + " must be in (" +
                     formatNumber(low_open) + ", " + formatNumber(high) + "], got " +
                     formatNumber(value));
  }
}

}  // namespace

void BlockFieldParams::validate() const {
  requireInRange(side_min, 0.0, 1.0, "side min [m]");
  requireInRange(side_max, 0.0, 1.0, "side max [m]");
  if (side_max < side_min) {
    throw InputError("block field: side max " + formatNumber(side_max) + " m is below side min " +
                     formatNumber(side_min) + " m");
  }
  requireInRange(height_min, 0.0, 0.5, "height min [m]");
  requireInRange(height_max, 0.0, 0.5, "height max [m]");
  if (height_max < height_min) {
    throw InputError("block field: height max " + formatNumber(height_max) +
                     " m is below height min " + formatNumber(height_min) + " m");
  }
  requireInRange(coverage, 0.0, 0.95, "coverage");
  if (!std::isfinite(rotated_fraction) || rotated_fraction < 0.0 || rotated_fraction > 1.0) {
    throw InputError("block field: rotated fraction must be in [0, 1], got " +
                     formatNumber(rotated_fraction));
  }
}

BlockField generateBlockField(const GridGeometry& geometry, const BlockFieldParams& params,
                              std::uint64_t seed) {
  params.validate();
  geometry.validate();
  BlockField field;
  field.heights = HeightGrid(geometry, 0.0);

  const cell_shapes::ScatterArea area =
      cell_shapes::scatterArea(geometry, 0.5 * params.side_max, params.coverage);
  const Eigen::Vector2d& low = area.low;
  const Eigen::Vector2d& high = area.high;
  const std::size_t target = area.target_cells;

  std::mt19937_64 rng(seed);
  std::vector<unsigned char> covered(geometry.cellCount(), 0);
  std::size_t covered_count = 0;
  while (covered_count < target) {
    if (field.blocks.size() == static_cast<std::size_t>(kMaxBlocks)) {
      throw InputError("block field: coverage " + formatNumber(params.coverage) +
                       " not reached with " + std::to_string(kMaxBlocks) + " blocks");
    }
    Block block;
    block.half_size = 0.5 * Eigen::Vector2d(uniform(rng, params.side_min, params.side_max),
                                            uniform(rng, params.side_min, params.side_max));
    block.height = uniform(rng, params.height_min, params.height_max);
    // Both draws happen for every block, so the sequence does not depend on
    // which blocks turn out rotated.
    const bool rotated = uniform01(rng) < params.rotated_fraction;
    const double yaw = uniform(rng, 0.0, 0.5 * std::numbers::pi);
    block.yaw = rotated ? yaw : 0.0;
    block.centre = {uniform(rng, low.x(), high.x()), uniform(rng, low.y(), high.y())};
    cell_shapes::forEachCellInRectangle(
        geometry, block.centre, block.half_size, block.yaw, [&](int i, int j) {
          const std::size_t k = static_cast<std::size_t>(i) * geometry.cols + j;
          field.heights.values()[k] = std::max(field.heights.values()[k], block.height);
          covered_count += covered[k] == 0 ? 1 : 0;
          covered[k] = 1;
        });
    field.blocks.push_back(block);
  }
  return field;
}

}  // namespace foothold
