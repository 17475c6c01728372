// Running independent trials on several threads.
//
// Data collection and the evaluations run many independent walks. Each walk
// owns its simulation (runWalk is thread-safe for distinct setups and for a
// shared read-only one), so they parallelise trivially: forEachTrial hands
// indices to `jobs` worker threads from a shared counter, in increasing
// order, and calls the work function once per index. Results must not
// depend on the order in which trials finish: callers derive every seed from
// the trial index (experiment_seeds.hpp) and store results by index.
#pragma once

#include <cstddef>
#include <functional>
#include <span>

namespace foothold {

/// Worker threads for `jobs`: jobs itself when ≥ 1, the number of hardware
/// threads (at least 1) when 0. InputError when negative.
[[nodiscard]] int resolveJobs(int jobs);

/// How forEachTrial runs.
struct ParallelOptions {
  int jobs = 0;  ///< worker threads; 0 = one per hardware thread (resolveJobs)
  /// Asked before each trial starts (from the worker threads; must be
  /// thread-safe): true = start no further trial; running ones finish.
  /// Empty = never stop early.
  std::function<bool()> stop_requested;
};

/// Calls work(trials[k]) for every k, on min(jobs, trials.size()) threads
/// (the calling thread alone when that is 1). Returns how many calls
/// completed. When a call throws, no further trial is started, the running
/// ones finish, and the first exception is rethrown after every thread has
/// joined.
std::size_t forEachTrial(std::span<const std::size_t> trials, const ParallelOptions& options,
                         const std::function<void(std::size_t trial)>& work);

}  // namespace foothold
