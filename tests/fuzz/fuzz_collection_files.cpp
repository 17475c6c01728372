// The files and values of a sharded, resumable collection, and the walk
// journal of a resumable evaluation or benchmark: the first byte picks the
// reader (the journal OUT.journal, the sample sidecar OUT.json, the --shard
// value, a record journal), the rest is its input. The journal is read against
// the identity its seeds were written for, so that mutations reach the
// trial blocks.
#include <string>

#include "foothold/harness/json_integers.hpp"
#include "foothold/harness/record_journal.hpp"
#include "foothold/harness/sample_files.hpp"
#include "foothold/harness/sample_journal.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foothold;
  if (size < 1) return 0;
  const std::string_view text = fuzz::asText(data + 1, size - 1);
  fuzz::expectReturnOrInputError([&] {
    switch (data[0] % 4) {
      case 0: {
        static const std::filesystem::path journal = fuzz::scratchFile("s.csv.journal");
        fuzz::writeFile(journal, text);
        const JournalIdentity identity{R"({"strategy":"fuzz"})", parseShard("2/3"), "a,b,leg"};
        for (const auto& [trial, samples] : readSampleJournal(journal, identity)) {
          // A block is kept only with a trailer that agrees with it.
          if (!samples.error.empty() && !samples.rows.empty()) __builtin_trap();
          (void)trial;
        }
        break;
      }
      case 1: {
        static const std::filesystem::path samples = fuzz::scratchFile("s.csv");
        fuzz::writeFile(sampleSidecarPath(samples), text);
        const SampleFileInfo info = readSampleSidecar(samples);
        if (info.shards.count < 1 || info.shards.indices.empty()) __builtin_trap();
        break;
      }
      case 3: {
        static const std::filesystem::path journal = fuzz::scratchFile("g.journal");
        fuzz::writeFile(journal, text);
        constexpr std::size_t kItems = 8;
        const auto records = readRecordJournal<int>(
            journal, R"({"fuzz":1})", kItems, "fuzz run",
            [](const nlohmann::json& record) { return jsonIntegerAt<int>(record, "v"); });
        for (const auto& [item, value] : records) {
          if (item >= kItems) __builtin_trap();
          (void)value;
        }
        break;
      }
      default: {
        const ShardSet shard = parseShard(text);
        if (shard.indices.size() != 1 || shard.indices[0] < 1 || shard.indices[0] > shard.count) {
          __builtin_trap();
        }
        break;
      }
    }
  });
  return 0;
}
