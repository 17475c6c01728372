// `foothold merge`: join the sample files of the shards of one collection
// (docs/cluster.md). The checks and the merge are foothold::mergeSampleFiles.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "foothold/harness/sample_files.hpp"

namespace foothold::cli {

void addMergeCommand(CLI::App& app) {
  struct MergeOptions {
    std::vector<std::string> parts;
    std::string out;
  };
  auto options = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand(
      "merge",
      "Join sample files of disjoint shards of one collection (`collect --shard k/n`) into one, "
      "records in trial order. Refuses parts of different protocols or seeds, different shard "
      "counts, or shards given twice. Merging every shard gives the unsharded run's file.");
  sub->add_option("parts", options->parts, "Sample CSV files (each with its .json sidecar).")
      ->required();
  sub->add_option("--out", options->out, "Output sample CSV.")->required();
  sub->callback([options] {
    std::vector<std::filesystem::path> parts(options->parts.begin(), options->parts.end());
    const SampleFileInfo info = mergeSampleFiles(parts, options->out);
    std::cout << fmt::format("merge: {} samples of {} trials from {} parts, shards {}{} -> {}\n",
                             info.samples, info.trials, parts.size(), info.shards.text(),
                             info.shards.complete() ? " (complete)" : " (incomplete)",
                             options->out);
  });
}

}  // namespace foothold::cli
