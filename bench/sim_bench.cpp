// Speed of the physics: the real-time factor (simulated seconds per wall
// second, on one core) of the hexapod walking with its controller on a rough
// height field of 400 × 400 cells of 5 mm. Target: at least 50×.
// Reported as the counter "rtf" (simulated seconds per second of wall
// time); the variants show where the time goes (the engine profile, solver
// iterations, terrain, the sensor map).
#include <benchmark/benchmark.h>

#include <string>

#include "foothold/harness/walk_run.hpp"
#include "foothold/terrain/terrain_generator.hpp"
#include "walk_bench_support.hpp"

namespace {

foothold::HeightGrid terrain(foothold::TerrainKind kind) {
  foothold::TerrainRequest request;
  request.kind = kind;
  request.size = Eigen::Vector2d(2.0, 2.0);  // 401 × 401 cells of 5 mm
  request.seed = 3;
  return foothold::generateTerrain(request);
}

void walk(benchmark::State& state, foothold::TerrainKind kind,
          const foothold::SimulationParams& engine,
          foothold::MapSource source = foothold::MapSource::kTruth) {
  foothold::WalkSetup setup;
  setup.terrain = terrain(kind);
  setup.path = foothold::parseWalkPath("forward 0.5");
  setup.sim = engine;
  setup.map_source = source;
  setup.record_trajectory = false;
  setup.seed = 1;
  foothold::bench::timeWalks(state, setup);
}

// configs/simulation-quickstep.yaml with `iterations` and `relaxation`.
foothold::SimulationParams quickStep(int iterations, double relaxation = 1.3) {
  foothold::SimulationParams p;
  p.direct_solver = false;
  p.time_step = 0.001;
  p.solver_iterations = iterations;
  p.solver_relaxation = relaxation;
  return p;
}

// The default engine (configs/simulation.yaml): the direct solver at 1/150 s.
void BM_WalkRough(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kRough, foothold::SimulationParams{});
}
BENCHMARK(BM_WalkRough)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WalkFlat(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kFlat, foothold::SimulationParams{});
}
BENCHMARK(BM_WalkFlat)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WalkRoughSensorMap(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kRough, foothold::SimulationParams{},
       foothold::MapSource::kSensor);
}
BENCHMARK(BM_WalkRoughSensorMap)->Unit(benchmark::kMillisecond)->Iterations(3);

// The direct solver at 1 ms: the accuracy reference, and what the step length buys.
void BM_WalkRoughDirect1ms(benchmark::State& state) {
  foothold::SimulationParams p;
  p.time_step = 0.001;
  walk(state, foothold::TerrainKind::kRough, p);
}
BENCHMARK(BM_WalkRoughDirect1ms)->Unit(benchmark::kMillisecond)->Iterations(3);

// QuickStep at 1 ms with 20 (the QuickStep engine profile), 10 and 40 iterations.
void BM_WalkRoughQuickStep(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kRough, quickStep(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_WalkRoughQuickStep)
    ->Arg(20)
    ->Arg(10)
    ->Arg(40)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
