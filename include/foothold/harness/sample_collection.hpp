// A whole collection run: trials in parallel, journal, resume, shards, output.
//
// collectSamples runs the trials of one shard of a protocol on `jobs`
// threads. Each finished trial goes to the journal (sample_journal.hpp) at
// once; when every trial of the shard is done the samples are written in
// trial order to OUT with its sidecar (sample_files.hpp), each atomically,
// and the journal is removed. Because every seed derives from (base seed,
// trial) and the output is ordered by trial, the file is the same for any
// number of jobs and for any interruption and resumption.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "foothold/harness/collection_protocol.hpp"
#include "foothold/harness/sample_files.hpp"

namespace foothold {

/// Progress of a collection run, reported after every trial.
struct CollectionProgress {
  std::size_t done = 0;     ///< trials of the shard complete (including resumed ones)
  std::size_t total = 0;    ///< trials of the shard
  std::size_t resumed = 0;  ///< trials taken from the journal
  std::size_t samples = 0;  ///< samples so far
  double elapsed = 0.0;     ///< wall time of this run [s]
};

/// How to run a collection.
struct CollectionOptions {
  std::filesystem::path out;  ///< the sample CSV (sidecar OUT.json, journal OUT.journal)
  int jobs = 0;               ///< worker threads; 0 = one per core
  ShardSet shard;             ///< one shard k/n (default 1/1: everything)
  /// Continue from OUT.journal. Without it an existing journal is an
  /// InputError (so that an interrupted sweep is never thrown away by accident).
  bool resume = false;
  /// When > 0, start no new trial once this many have completed in this run,
  /// and leave the journal for --resume (simulates an interruption).
  std::size_t stop_after = 0;
  /// When it becomes true (a signal handler), start no new trial.
  const std::atomic<bool>* stop = nullptr;
  /// Called after every trial, serialised (never concurrently).
  std::function<void(const CollectionProgress&)> progress;
};

/// What a collection run did.
struct CollectionSummary {
  std::size_t trials = 0;                  ///< trials of the shard
  std::size_t resumed = 0;                 ///< taken from the journal
  std::size_t ran = 0;                     ///< run now
  std::size_t samples = 0;                 ///< samples of the completed trials
  std::size_t dropped = 0;                 ///< stances of interest without a sample
  std::vector<std::size_t> failed_trials;  ///< trials whose simulation diverged
  /// Every trial of the shard is done and OUT is written; false when stopped
  /// early (the journal holds the completed trials).
  bool complete = false;
  double wall_time = 0.0;  ///< [s]
};

/// Runs one shard of `protocol` (see the header comment). InputError for a
/// bad protocol, options, or a journal that does not belong to this run;
/// exceptions of a trial other than SimulationError (which a trial records)
/// stop the run after the running trials finish, with the journal kept.
CollectionSummary collectSamples(const CollectionProtocol& protocol,
                                 const CollectionOptions& options);

}  // namespace foothold
