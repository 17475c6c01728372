// Speed of data collection: trials per second on one core for each strategy
// (one trial = one simulated walk turned into samples), and the scaling of a
// collection from 1 to 2 worker threads (trials per wall-clock second; on a
// machine of 2 cores the ideal is 2×). The wall time of `reproduce --quick`
// is measured by running the command (docs/experiments.md).
#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "foothold/harness/parallel_trials.hpp"
#include "foothold/harness/sample_collector.hpp"

namespace {

void trials(benchmark::State& state, foothold::CollectionStrategy strategy) {
  const foothold::SampleCollector collector(foothold::defaultCollectionProtocol(strategy));
  std::size_t trial = 0, samples = 0;
  for (auto _ : state) {
    const foothold::TrialSamples t = collector.run(trial);
    trial = (trial + 1) % collector.protocol().trialCount();
    samples += t.rows.size();
  }
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}

// One random trial: a 0.5 m walk over a fresh 2 × 2 m rough terrain.
void BM_RandomTrial(benchmark::State& state) {
  trials(state, foothold::CollectionStrategy::kRandom);
}
BENCHMARK(BM_RandomTrial)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// One primitive trial: a 0.08 m walk on flat ground with three stamped primitives.
void BM_PrimitiveTrial(benchmark::State& state) {
  trials(state, foothold::CollectionStrategy::kPrimitives);
}
BENCHMARK(BM_PrimitiveTrial)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Eight primitive trials on state.range(0) threads.
void BM_PrimitiveCollectionJobs(benchmark::State& state) {
  const foothold::SampleCollector collector(
      foothold::defaultCollectionProtocol(foothold::CollectionStrategy::kPrimitives));
  std::vector<std::size_t> indices(8);
  std::iota(indices.begin(), indices.end(), 100);
  foothold::ParallelOptions options;
  options.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    foothold::forEachTrial(indices, options, [&](std::size_t t) {
      benchmark::DoNotOptimize(collector.run(t).rows.size());
    });
  }
  state.counters["trials_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * indices.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PrimitiveCollectionJobs)
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
