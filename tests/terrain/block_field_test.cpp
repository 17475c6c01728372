#include "foothold/terrain/block_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "foothold/core/error.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace foothold {
namespace {

TEST(BlockField, EachCellIsTheHighestBlockOverItOrTheGround) {
  const GridGeometry g = terrainGeometry({0.5, 0.4});
  BlockFieldParams params;
  params.rotated_fraction = 0.5;
  const BlockField field = generateBlockField(g, params, 3);
  ASSERT_GT(field.blocks.size(), 5u);
  int rotated = 0;
  for (const Block& b : field.blocks) {
    EXPECT_GE(2.0 * b.half_size.minCoeff(), params.side_min);
    EXPECT_LE(2.0 * b.half_size.maxCoeff(), params.side_max);
    EXPECT_GE(b.height, params.height_min);
    EXPECT_LE(b.height, params.height_max);
    rotated += b.yaw != 0.0 ? 1 : 0;
  }
  EXPECT_GT(rotated, 0);
  EXPECT_LT(rotated, static_cast<int>(field.blocks.size()));
  std::size_t covered = 0;
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      const Eigen::Vector2d p = cellCentre(g, {i, j});
      double expected = 0.0;
      for (const Block& b : field.blocks) {
        const Eigen::Vector2d d = p - b.centre;
        const double u = std::cos(b.yaw) * d.x() + std::sin(b.yaw) * d.y();
        const double v = -std::sin(b.yaw) * d.x() + std::cos(b.yaw) * d.y();
        if (std::abs(u) < b.half_size.x() && std::abs(v) < b.half_size.y())
          expected = std::max(expected, b.height);
      }
      ASSERT_EQ(field.heights(i, j), expected) << i << ", " << j;
      covered += expected > 0.0 ? 1 : 0;
    }
  }
  EXPECT_GE(static_cast<double>(covered) / g.cellCount(), params.coverage);
}

TEST(BlockField, BadParametersAreInputErrors) {
  const GridGeometry g = terrainGeometry({0.2, 0.2});
  const auto fails = [&](auto change) {
    BlockFieldParams params;
    change(params);
    EXPECT_THROW((void)generateBlockField(g, params, 1), InputError);
  };
  fails([](BlockFieldParams& p) { p.side_min = 0.0; });
  fails([](BlockFieldParams& p) { p.side_max = 0.03; });
  fails([](BlockFieldParams& p) { p.height_min = 0.05; });
  fails([](BlockFieldParams& p) { p.coverage = 0.0; });
  fails([](BlockFieldParams& p) { p.rotated_fraction = 1.5; });
}

}  // namespace
}  // namespace foothold
