// Choosing a foothold with the foothold library, without the simulator:
// learn a decision surface from slip samples, then score the 15 × 15 window
// around a nominal foothold on a terrain map and pick the best cell.
//
// The samples here are synthetic (slip grows with K2, the local roughness),
// so the example runs on its own; on a robot they come from `foothold
// collect` or from the robot's own stances.
#include <cstdio>
#include <memory>
#include <random>

#include "foothold/learning/decision_surface.hpp"
#include "foothold/learning/discretiser.hpp"
#include "foothold/selection/surface_planner.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/terrain_generator.hpp"

int main() {
  using namespace foothold;

  // 1. A terrain map: 1 × 1 m of rough ground, 5 mm cells (or loadHeightGrid("map.csv")).
  const HeightGrid map = generateRoughTerrain(terrainGeometry({1.0, 1.0}), {}, /*seed=*/1);

  // 2. Slip samples: K1..K4 of the cell a foot stood on and its slip r.
  SampleSet samples;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> k1(-0.05, 0.05), k2(0.0, 0.1), noise(-0.02, 0.02);
  for (int s = 0; s < 2000; ++s) {
    const double a = k1(rng), b = k2(rng);
    samples.samples.push_back({{a, b, 0.0, 0.0}, 0.05 + 4.0 * b + 2.0 * a * a + noise(rng)});
  }

  // 3. Learn: bin the samples in (K1, K2), fit a cubic by least squares.
  const std::vector<CoefficientId> inputs{CoefficientId::kK1, CoefficientId::kK2};
  const auto surface = std::make_shared<const DecisionSurface>(DecisionSurface::fit(
      discretiseSamples(samples, inputs, {.bins_per_axis = 10}), {.degree = 3}));

  // 4. Select: Q = P(K1, K2) + 8·K4 over the window around the nominal foothold.
  SurfacePlanner selector(surface, LearnedPlannerParams{});
  SelectionWorkspace workspace;  // reused across calls: no allocation after the first
  const FootholdQuery query{.map = map, .nominal_xy = {0.5, 0.5}};
  const FootholdChoice choice = selector.choose(query, workspace);

  if (!choice.found) {
    std::puts("no acceptable foothold in the window");
    return 1;
  }
  std::printf("fit: %d points, rms residual %.4f\n", surface->statistics().points,
              surface->statistics().rms_residual);
  std::printf(
      "chosen cell (%d, %d) at x = %.3f m, y = %.3f m, z = %.4f m, Q = %.4f (%d acceptable)\n",
      choice.cell.row, choice.cell.col, choice.position.x(), choice.position.y(),
      choice.position.z(), choice.q, choice.acceptable_cells);
  return 0;
}
