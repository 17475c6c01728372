// A program outside the foothold tree, built against an installed foothold:
// it loads the shipped learned model, picks a foothold on generated rough
// ground, and (in a full install) starts the ODE runtime, so that every
// layer's library and its dependencies resolve at link time.
#include <cstdio>
#include <memory>

#include "foothold/learning/slip_model.hpp"
#include "foothold/selection/slip_model_planner.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#ifdef CONSUMER_WITH_SIMULATOR
#include "foothold/sim/ode_runtime.hpp"
#endif

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MODEL.json\n");
    return 2;
  }
#ifdef CONSUMER_WITH_SIMULATOR
  foothold::prepareOdeForThisThread();
#endif
  const foothold::HeightGrid map =
      foothold::generateRoughTerrain(foothold::terrainGeometry({1.0, 1.0}), {}, /*seed=*/1);
  auto model = std::make_shared<const foothold::SlipModel>(foothold::loadSlipModel(argv[1]));
  foothold::SlipModelPlanner selector(model);
  foothold::SelectionWorkspace workspace;
  const foothold::FootholdChoice choice =
      selector.choose({.map = map, .nominal_xy = {0.5, 0.5}}, workspace);
  if (!choice.found) {
    std::fprintf(stderr, "no foothold found\n");
    return 1;
  }
  std::printf("foothold (%.3f, %.3f, %.4f) m, Q %.4f, %d acceptable cells\n", choice.position.x(),
              choice.position.y(), choice.position.z(), choice.q, choice.acceptable_cells);
  return 0;
}
