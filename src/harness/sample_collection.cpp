#include "foothold/harness/sample_collection.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <system_error>

#include "foothold/core/error.hpp"
#include "foothold/harness/parallel_trials.hpp"
#include "foothold/harness/sample_collector.hpp"
#include "foothold/harness/sample_journal.hpp"

namespace foothold {

CollectionSummary collectSamples(const CollectionProtocol& protocol,
                                 const CollectionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.out.empty()) throw InputError("collect: no output file");
  if (options.shard.indices.size() != 1) {
    throw InputError("collect: a run covers exactly one shard, not " + options.shard.text());
  }
  (void)resolveJobs(options.jobs);
  const SampleCollector collector(protocol);
  const JournalIdentity identity{protocolDescription(collector.protocol()), options.shard,
                                 collector.header()};

  std::vector<std::size_t> shard_trials;
  for (std::size_t t = 0; t < collector.protocol().trialCount(); ++t) {
    if (options.shard.contains(t)) shard_trials.push_back(t);
  }

  const std::filesystem::path journal_path = sampleJournalPath(options.out);
  std::map<std::size_t, TrialSamples> done;
  std::error_code ec;
  if (std::filesystem::exists(journal_path, ec)) {
    if (!options.resume) {
      throw InputError(journal_path.string() +
                       " exists: an interrupted collection; continue it with --resume, or delete "
                       "it to start afresh");
    }
    done = readSampleJournal(journal_path, identity);
    // The shard is part of the journal's identity, so a trial outside it is
    // an edited or corrupt journal: its rows would enter the result.
    for (const auto& [t, samples] : done) {
      if (!std::binary_search(shard_trials.begin(), shard_trials.end(), t)) {
        throw InputError(journal_path.string() + ": the journal holds trial " + std::to_string(t) +
                         ", which is not one of this shard's " +
                         std::to_string(shard_trials.size()) +
                         " trials; the journal is corrupt: delete it to start afresh");
      }
    }
  }

  CollectionSummary summary;
  summary.trials = shard_trials.size();
  summary.resumed = done.size();
  std::vector<std::size_t> remaining;
  for (std::size_t t : shard_trials) {
    if (!done.contains(t)) remaining.push_back(t);
  }

  CollectionProgress progress;
  progress.total = shard_trials.size();
  progress.resumed = done.size();
  progress.done = done.size();
  for (const auto& [t, s] : done)
    progress.samples += s.rows.size();
  if (options.progress) options.progress(progress);

  {
    SampleJournalWriter journal(journal_path, identity, done);
    std::mutex mutex;
    std::atomic<bool> limit_reached{false};
    ParallelOptions parallel;
    parallel.jobs = options.jobs;
    parallel.stop_requested = [&]() {
      return limit_reached.load() || (options.stop != nullptr && options.stop->load());
    };
    forEachTrial(remaining, parallel, [&](std::size_t trial) {
      TrialSamples samples = collector.run(trial);
      journal.append(samples);
      const std::lock_guard lock(mutex);
      ++summary.ran;
      progress.done += 1;
      progress.samples += samples.rows.size();
      progress.elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      done[trial] = std::move(samples);
      if (options.progress) options.progress(progress);
      if (options.stop_after > 0 && summary.ran >= options.stop_after) limit_reached.store(true);
    });
  }

  for (const auto& [t, s] : done) {
    summary.samples += s.rows.size();
    summary.dropped += s.dropped;
    if (!s.error.empty()) summary.failed_trials.push_back(t);
  }
  summary.complete = done.size() == shard_trials.size();
  if (summary.complete) {
    std::vector<std::string> rows;
    rows.reserve(summary.samples);
    for (const auto& [t, s] : done)
      rows.insert(rows.end(), s.rows.begin(), s.rows.end());
    SampleFileInfo info;
    info.protocol = identity.protocol;
    info.shards = options.shard.count == 1 ? ShardSet{} : options.shard;
    info.trials = summary.trials;
    info.samples = summary.samples;
    info.dropped = summary.dropped;
    info.failed_trials = summary.failed_trials;
    writeSampleFile(options.out, collector.header(), rows, info);
    std::filesystem::remove(journal_path, ec);
  }
  summary.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace foothold
