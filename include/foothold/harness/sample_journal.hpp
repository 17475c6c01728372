// The journal of a collection in progress: what makes --resume possible.
//
// While a collection runs, every finished trial is appended to OUT.journal
// as one block — its records, then a trailer line "#trial t rows dropped
// status" — written in one piece and flushed, so that a run killed at any
// moment leaves at most one torn block at the end. Reading keeps only the
// blocks whose trailer is complete and agrees with the block; a resumed run
// rewrites the journal with those (dropping a torn tail) and runs the
// other trials. The journal starts with the protocol description, the shard
// and the CSV header, and a journal of another protocol, shard or header is
// refused rather than mixed in.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>

#include "foothold/harness/sample_collector.hpp"
#include "foothold/harness/sample_files.hpp"

namespace foothold {

/// OUT.journal for OUT.
[[nodiscard]] std::filesystem::path sampleJournalPath(const std::filesystem::path& samples);

/// What a journal must belong to.
struct JournalIdentity {
  std::string protocol;  ///< protocolDescription()
  ShardSet shard;
  std::string header;  ///< the CSV header line
};

/// The complete trial blocks of the journal at `path`, by trial. InputError
/// when the file cannot be read, is not a journal, or belongs to another
/// protocol, shard or header (the message says which).
[[nodiscard]] std::map<std::size_t, TrialSamples> readSampleJournal(
    const std::filesystem::path& path, const JournalIdentity& identity);

/// Appends trial blocks to a journal; append() may be called from several
/// threads.
class SampleJournalWriter {
 public:
  /// Writes a fresh journal holding `identity` and the blocks of `existing`
  /// (atomically), then opens it for appending. InputError when it cannot.
  SampleJournalWriter(const std::filesystem::path& path, const JournalIdentity& identity,
                      const std::map<std::size_t, TrialSamples>& existing);
  /// Writes one block and flushes it. InputError when the write fails.
  void append(const TrialSamples& trial);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::mutex mutex_;
};

}  // namespace foothold
