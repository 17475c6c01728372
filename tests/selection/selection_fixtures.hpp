// Synthetic maps and surfaces for the selection tests, all in closed form.
#pragma once

#include <cmath>
#include <memory>

#include "foothold/grid/grid.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "learning/synthetic_samples.hpp"

namespace foothold::testing {

inline constexpr double kResolution = 0.005;  // the default cell side [m]
inline constexpr int kMapCells = 60;          // maps are 60 × 60 cells (0.3 m)

inline GridGeometry testGeometry() {
  GridGeometry g;
  g.rows = kMapCells;
  g.cols = kMapCells;
  g.resolution = kResolution;
  return g;
}

/// z = 0 for columns < edge_col, z = height from edge_col on (a cliff of
/// `height` whose top starts at column edge_col).
inline HeightGrid stepMap(int edge_col, double height) {
  HeightGrid map(testGeometry(), 0.0);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = edge_col; c < map.cols(); ++c)
      map(r, c) = height;
  }
  return map;
}

/// z = curvature · |xy − apex|² (a bowl with its lowest point at apex).
inline HeightGrid bowlMap(const Eigen::Vector2d& apex, double curvature) {
  HeightGrid map(testGeometry(), 0.0);
  for (int r = 0; r < map.rows(); ++r) {
    for (int c = 0; c < map.cols(); ++c) {
      map(r, c) = curvature * (cellCentre(map.geometry(), {r, c}) - apex).squaredNorm();
    }
  }
  return map;
}

/// A K1,K2 surface fitted (exactly, noise-free, degree 1) to slip = 0.05 +
/// k2_weight · K2 over K1 ∈ [−0.05, 0.05] m, K2 ∈ [0, 0.1] m: it penalises
/// rough and sloped cells only.
inline std::shared_ptr<const DecisionSurface> k2PenaltySurface(double k2_weight = 3.0) {
  CoefficientBox box;
  box.lower = {-0.05, 0.0, 2.0, 0.0};
  box.upper = {0.05, 0.1, 3.1, 0.05};
  const SampleSet samples = makeSyntheticSamples(
      200, 0.0, [&](const TerrainCoefficients& k) { return 0.05 + k2_weight * k.k2; },
      kSyntheticSeed, box);
  return std::make_shared<const DecisionSurface>(DecisionSurface::fit(
      trainingPointsFromSamples(samples, parseInputList("K1,K2")), FitOptions{1}));
}

}  // namespace foothold::testing
