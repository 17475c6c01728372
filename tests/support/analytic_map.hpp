// A height map sampled from a closed-form surface z = height(x, y) at the
// cell centres, for the tests that compare features with their closed forms.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "foothold/grid/grid.hpp"

namespace foothold::test_support {

inline HeightGrid analyticMap(int rows, int cols, double resolution, const Eigen::Vector2d& origin,
                              const std::function<double(double, double)>& height) {
  GridGeometry g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = resolution;
  g.origin = origin;
  HeightGrid map(g);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const Eigen::Vector2d c = cellCentre(g, {i, j});
      map(i, j) = height(c.x(), c.y());
    }
  }
  return map;
}

}  // namespace foothold::test_support
