// Timing whole walks, shared by the simulator's and the viewer's benchmarks:
// each iteration runs one walk, and the counters give the real-time factor
// (simulated seconds per wall second) and the simulated time per walk.
#pragma once

#include <benchmark/benchmark.h>

#include "foothold/harness/walk_run.hpp"

namespace foothold::bench {

inline void timeWalks(benchmark::State& state, const WalkSetup& setup) {
  double simulated = 0.0;
  for (auto _ : state) {
    const WalkResult r = runWalk(setup);
    benchmark::DoNotOptimize(r.mean_slip);
    simulated += r.sim_time;
  }
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_s"] = simulated / static_cast<double>(state.iterations());
}

}  // namespace foothold::bench
