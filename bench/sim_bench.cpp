// Speed of the physics: the real-time factor (simulated seconds per wall
// second, on one core) of the hexapod walking with its controller on a rough
// height field of 400 × 400 cells of 5 mm. Issue target: at least 50×.
// Reported as the counter "rtf" (simulated seconds per second of wall
// time); the variants show where the time goes (solver iterations, terrain,
// the sensor map).
#include <benchmark/benchmark.h>

#include <string>

#include "foothold/experiments/walk_run.hpp"
#include "foothold/terrain/terrain_generator.hpp"

namespace {

foothold::HeightGrid terrain(foothold::TerrainKind kind) {
  foothold::TerrainRequest request;
  request.kind = kind;
  request.size = Eigen::Vector2d(2.0, 2.0);  // 401 × 401 cells of 5 mm
  request.seed = 3;
  return foothold::generateTerrain(request);
}

void walk(benchmark::State& state, foothold::TerrainKind kind, int iterations,
          foothold::MapSource source,
          double relaxation = foothold::SimulationParams{}.solver_relaxation,
          const foothold::SimulationParams& engine = foothold::SimulationParams{}) {
  foothold::WalkSetup setup;
  setup.terrain = terrain(kind);
  setup.path = foothold::parseWalkPath("forward 0.5");
  setup.sim = engine;
  setup.sim.solver_iterations = iterations;
  setup.sim.solver_relaxation = relaxation;
  setup.map_source = source;
  setup.record_trajectory = false;
  setup.seed = 1;
  double simulated = 0.0;
  for (auto _ : state) {
    const foothold::WalkResult r = foothold::runWalk(setup);
    benchmark::DoNotOptimize(r.mean_slip);
    simulated += r.sim_time;
  }
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_s"] = simulated / static_cast<double>(state.iterations());
}

void BM_WalkRough(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kRough, static_cast<int>(state.range(0)),
       foothold::MapSource::kTruth);
}
BENCHMARK(BM_WalkRough)->Arg(20)->Arg(10)->Arg(40)->Unit(benchmark::kMillisecond)->Iterations(3);

// 10 iterations with SOR 1.7: walking slip within the default's spread of
// the direct solver's, but it fails the friction tests (docs/simulator.md
// "Speed"); kept to show what a cheaper solver setting buys.
void BM_WalkRoughRelaxed(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kRough, 10, foothold::MapSource::kTruth, 1.7);
}
BENCHMARK(BM_WalkRoughRelaxed)->Unit(benchmark::kMillisecond)->Iterations(3);

// configs/simulation-fast.yaml: the direct solver at 1/150 s steps
// (docs/simulator.md "A faster profile").
foothold::SimulationParams fastProfile() {
  foothold::SimulationParams p;
  p.direct_solver = true;
  p.time_step = 1.0 / 150.0;
  return p;
}

void BM_WalkRoughFastProfile(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kRough, 20, foothold::MapSource::kTruth,
       foothold::SimulationParams{}.solver_relaxation, fastProfile());
}
BENCHMARK(BM_WalkRoughFastProfile)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WalkRoughDirect(benchmark::State& state) {
  foothold::SimulationParams p;
  p.direct_solver = true;
  walk(state, foothold::TerrainKind::kRough, 20, foothold::MapSource::kTruth,
       foothold::SimulationParams{}.solver_relaxation, p);
}
BENCHMARK(BM_WalkRoughDirect)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WalkFlat(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kFlat, 20, foothold::MapSource::kTruth);
}
BENCHMARK(BM_WalkFlat)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_WalkRoughSensorMap(benchmark::State& state) {
  walk(state, foothold::TerrainKind::kRough, 20, foothold::MapSource::kSensor);
}
BENCHMARK(BM_WalkRoughSensorMap)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
