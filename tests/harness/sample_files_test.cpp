// Sample files: shards, the sidecar, and merging with its refusals.
#include "foothold/harness/sample_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "foothold/core/error.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using testing_support::readFile;
using testing_support::ScratchDirectory;

const std::string kHeader = "K1,K2,K3,K4,slip,trial,leg";
const std::string kProtocol = R"({"seed":1,"strategy":"random","trials":6})";

// Record of trial t, leg l (the other fields are arbitrary numbers).
std::string record(int trial, const std::string& leg) {
  return "0.001,0.002,3," + std::to_string(0.001 * trial) + ",0.05," + std::to_string(trial) + "," +
         leg;
}

SampleFileInfo info(int shard, int count, std::vector<std::string>& rows,
                    const std::string& protocol = kProtocol) {
  SampleFileInfo i;
  i.protocol = protocol;
  i.shards.count = count;
  i.shards.indices = {shard};
  rows.clear();
  for (int t = 0; t < 6; ++t) {
    if (t % count != shard - 1) continue;
    ++i.trials;
    rows.push_back(record(t, "LF"));
    rows.push_back(record(t, "RM"));
  }
  i.samples = rows.size();
  return i;
}

TEST(ShardSet, ParsesKOverNAndAssignsTrialsRoundRobin) {
  const ShardSet s = parseShard("2/3");
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.indices, std::vector<int>{2});
  EXPECT_FALSE(s.contains(0));
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(4));
  EXPECT_EQ(s.text(), "2/3");
  EXPECT_TRUE(ShardSet{}.complete());
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/2", "1/2/3", ""}) {
    EXPECT_THROW((void)parseShard(bad), InputError) << bad;
  }
}

class SampleFiles : public ScratchDirectory {};

TEST_F(SampleFiles, WritesTheSidecarAndReadsItBack) {
  std::vector<std::string> rows;
  const SampleFileInfo written = info(1, 2, rows);
  writeSampleFile(dir_ / "a.csv", kHeader, rows, written);
  const SampleFileInfo read = readSampleSidecar(dir_ / "a.csv");
  EXPECT_EQ(read.shards.text(), "1/2");
  EXPECT_EQ(read.samples, rows.size());
  EXPECT_EQ(read.trials, 3u);
  EXPECT_EQ(readFile(dir_ / "a.csv").substr(0, kHeader.size() + 1), kHeader + "\n");
  EXPECT_THROW((void)readSampleSidecar(dir_ / "missing.csv"), InputError);
}

// Found by fuzz_collection_files: a count written as 1e43 or 2.5 was cast to
// an int unchecked (undefined behaviour); now it is bad input naming the key.
TEST_F(SampleFiles, RefusesACountThatIsNoWholeNumberOfItsType) {
  std::vector<std::string> rows;
  writeSampleFile(dir_ / "a.csv", kHeader, rows, info(1, 2, rows));
  const fs::path sidecar = sampleSidecarPath(dir_ / "a.csv");
  const nlohmann::json good = nlohmann::json::parse(readFile(sidecar));
  for (const auto& [key, value] : std::vector<std::pair<std::string, nlohmann::json>>{
           {"format_version", 1.1111e43}, {"trials", -3}, {"samples", 2.5}, {"trials", 1e300}}) {
    nlohmann::json bad = good;
    bad[key] = value;
    std::ofstream(sidecar) << bad.dump();
    try {
      (void)readSampleSidecar(dir_ / "a.csv");
      ADD_FAILURE() << key << " = " << value.dump() << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST_F(SampleFiles, MergingAllShardsGivesTheRecordsInTrialOrderAsOneShard) {
  std::vector<std::string> rows, all;
  std::vector<fs::path> parts;
  for (int k : {3, 1, 2}) {  // any order of the parts
    writeSampleFile(dir_ / ("p" + std::to_string(k) + ".csv"), kHeader, rows, info(k, 3, rows));
    parts.push_back(dir_ / ("p" + std::to_string(k) + ".csv"));
  }
  const SampleFileInfo merged = mergeSampleFiles(parts, dir_ / "all.csv");
  EXPECT_TRUE(merged.shards.complete());
  EXPECT_EQ(merged.shards.text(), "1/1");
  EXPECT_EQ(merged.trials, 6u);
  std::string expected = kHeader + "\n";
  for (int t = 0; t < 6; ++t)
    expected += record(t, "LF") + "\n" + record(t, "RM") + "\n";
  EXPECT_EQ(readFile(dir_ / "all.csv"), expected);
}

TEST_F(SampleFiles, MergingSomeShardsRecordsWhichOnes) {
  std::vector<std::string> rows;
  writeSampleFile(dir_ / "p1.csv", kHeader, rows, info(1, 3, rows));
  writeSampleFile(dir_ / "p3.csv", kHeader, rows, info(3, 3, rows));
  const std::vector<fs::path> parts{dir_ / "p1.csv", dir_ / "p3.csv"};
  const SampleFileInfo merged = mergeSampleFiles(parts, dir_ / "some.csv");
  EXPECT_EQ(merged.shards.text(), "1,3/3");
  EXPECT_FALSE(merged.shards.complete());
  // The partial merge merges on with the missing shard.
  writeSampleFile(dir_ / "p2.csv", kHeader, rows, info(2, 3, rows));
  const std::vector<fs::path> rest{dir_ / "some.csv", dir_ / "p2.csv"};
  EXPECT_TRUE(mergeSampleFiles(rest, dir_ / "all.csv").shards.complete());
}

TEST_F(SampleFiles, RefusesPartsOfDifferentExperiments) {
  std::vector<std::string> rows;
  writeSampleFile(dir_ / "p1.csv", kHeader, rows, info(1, 2, rows));
  writeSampleFile(dir_ / "p2.csv", kHeader, rows, info(2, 2, rows));
  writeSampleFile(dir_ / "seed2.csv", kHeader, rows,
                  info(2, 2, rows, R"({"seed":2,"strategy":"random","trials":6})"));
  writeSampleFile(dir_ / "of3.csv", kHeader, rows, info(2, 3, rows));
  const auto refuses = [&](std::vector<fs::path> parts, const std::string& words) {
    try {
      (void)mergeSampleFiles(parts, dir_ / "out.csv");
      ADD_FAILURE() << "merged " << parts.back();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir_ / "out.csv"));
  };
  refuses({dir_ / "p1.csv", dir_ / "seed2.csv"}, "seed");
  refuses({dir_ / "p1.csv", dir_ / "of3.csv"}, "shards");
  refuses({dir_ / "p1.csv", dir_ / "p1.csv"}, "more than one part");
  refuses({}, "no sample file");

  // Other columns, and a CSV that disagrees with its sidecar.
  writeSampleFile(dir_ / "cols.csv", kHeader + ",extra", {}, [&] {
    SampleFileInfo i = info(2, 2, rows);
    i.samples = 0;
    return i;
  }());
  refuses({dir_ / "p1.csv", dir_ / "cols.csv"}, "other columns");
  std::ofstream(dir_ / "p2.csv", std::ios::app) << record(5, "LR") << "\n";
  refuses({dir_ / "p1.csv", dir_ / "p2.csv"}, "sidecar says");
}

}  // namespace
}  // namespace foothold
