// Sample files of a collection: the CSV, its sidecar, shards and merging.
//
// A collection writes OUT (CSV: K1,K2,K3,K4,slip and the collector's
// descriptive columns, one record per sample, in trial order; readable by
// loadSampleSet and `foothold learn`) and OUT.json, the sidecar: the
// protocol's canonical description, the shards the file holds, and counts.
// The sidecar is what lets `foothold merge` refuse parts of different
// experiments: two files are parts of one experiment when their protocol
// descriptions are equal and their shard counts agree.
//
// Shards: shard k (1-based) of n holds the trials t with t mod n = k − 1,
// interleaved so that every shard gets a similar mix of terrains or
// primitives. Merging every shard of n gives a file identical, byte for
// byte, to the unsharded run's (and a sidecar that says shard 1/1).
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace foothold {

/// The shards of a protocol a file or a run covers.
struct ShardSet {
  int count = 1;                ///< n ≥ 1
  std::vector<int> indices{1};  ///< sorted, distinct, each in [1, n]

  /// Every shard of n is present.
  [[nodiscard]] bool complete() const noexcept { return static_cast<int>(indices.size()) == count; }
  /// Trial t belongs to one of the indices.
  [[nodiscard]] bool contains(std::size_t trial) const noexcept;
  /// "k/n" for one shard, "k1,k2/n" for several.
  [[nodiscard]] std::string text() const;
};

/// Parses "k/n" (1 ≤ k ≤ n ≤ 100000). InputError naming the text otherwise.
[[nodiscard]] ShardSet parseShard(std::string_view text);

/// What a sample file's sidecar records.
struct SampleFileInfo {
  std::string protocol;  ///< canonical protocol description (one-line JSON)
  ShardSet shards;
  std::size_t trials = 0;   ///< trials of the protocol in these shards (all run)
  std::size_t samples = 0;  ///< records in the CSV
  std::size_t dropped = 0;  ///< stances of interest that gave no sample
  /// Trials whose simulation diverged (no samples; reproducible from the seed).
  std::vector<std::size_t> failed_trials;
};

/// OUT.json for OUT.
[[nodiscard]] std::filesystem::path sampleSidecarPath(const std::filesystem::path& samples);

/// Writes the CSV (header line, then `rows`) and its sidecar, each atomically.
void writeSampleFile(const std::filesystem::path& path, const std::string& header,
                     std::span<const std::string> rows, const SampleFileInfo& info);

/// Reads OUT.json for OUT. InputError when missing or malformed.
[[nodiscard]] SampleFileInfo readSampleSidecar(const std::filesystem::path& samples);

/// Joins sample files of disjoint shards of one protocol into `out`
/// (records sorted by trial, stably; sidecar with the union of the shards,
/// "1/1" when complete). InputError, writing nothing, when: fewer than one
/// part; a part or its sidecar is missing or malformed; the protocols differ
/// (the message names the first differing key, e.g. seed); the shard counts
/// differ; two parts share a shard; the headers differ; a part's record
/// count disagrees with its sidecar. Returns the merged sidecar.
SampleFileInfo mergeSampleFiles(std::span<const std::filesystem::path> parts,
                                const std::filesystem::path& out);

}  // namespace foothold
