// Seeds of the trials and runs of an experiment.
//
// Every random choice of an experiment (a trial's terrain, the noise and
// planner draws of a walk) comes from a seed derived from the experiment's
// base seed, a stream (what the seed is for) and the trial or run index
// only. So the samples of trial 17 are the same whether it runs first or
// last, on one thread or eight, in one process or in shard 3 of 10 on
// another machine; and two streams of one base seed (the terrains of data
// collection and those of the evaluation) never coincide.
#pragma once

#include <cstdint>

namespace foothold {

/// What a derived seed is for. The values are part of the file formats'
/// meaning (a sample file records trial seeds): never renumber them.
enum class SeedStream : std::uint64_t {
  kCollectionTerrain = 1,      ///< the rough terrain of a random-strategy collection trial
  kCollectionRun = 2,          ///< the walk of a collection trial (noise, solver, random planner)
  kCollectionProbe = 3,        ///< the probe walk that finds the primitives' footholds
  kEvaluationTerrain = 4,      ///< the rough terrain of evaluation run r (Fig. 7)
  kEvaluationRun = 5,          ///< the walk of evaluation run r
  kScenarioRun = 6,            ///< the walks of the rocky scenario (Figs. 8–10)
  kGauntletTerrain = 7,        ///< scene i of every family of the terrain-family benchmark
  kGauntletRun = 8,            ///< walk i of the terrain-family benchmark (every planner)
  kCollectionFamilyScene = 9,  ///< the scene of a families-strategy collection trial
  kTrainingSelection = 10,     ///< the benchmark seed of `train`'s walks that choose k
};

/// SplitMix64's finaliser: a bijection of 64-bit words with good avalanche.
[[nodiscard]] std::uint64_t mixSeed(std::uint64_t x) noexcept;

/// The seed of item `index` of `stream` for base seed `base`: a pure function
/// of the three, equal on every platform.
[[nodiscard]] std::uint64_t deriveSeed(std::uint64_t base, SeedStream stream,
                                       std::uint64_t index) noexcept;

}  // namespace foothold
