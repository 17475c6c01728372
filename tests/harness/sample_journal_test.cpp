// The collection journal: complete blocks survive, torn ones are dropped,
// a journal of another experiment is refused.
#include "foothold/harness/sample_journal.hpp"

#include <gtest/gtest.h>

#include "foothold/core/error.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using testing_support::ScratchDirectory;

class SampleJournal : public ScratchDirectory {
 protected:
  JournalIdentity identity_{R"({"seed":1})", ShardSet{}, "K1,K2,K3,K4,slip,trial"};

  static TrialSamples trial(std::size_t t, std::size_t rows) {
    TrialSamples s;
    s.trial = t;
    for (std::size_t r = 0; r < rows; ++r) {
      s.rows.push_back("0.1,0.2,3,0.004," + std::to_string(r) + "," + std::to_string(t));
    }
    s.dropped = t % 2;
    return s;
  }
};

TEST_F(SampleJournal, KeepsEveryCompleteBlock) {
  const fs::path path = dir_ / "s.csv.journal";
  {
    SampleJournalWriter writer(path, identity_, {});
    writer.append(trial(4, 3));
    writer.append(trial(1, 0));
    TrialSamples failed;
    failed.trial = 2;
    failed.error = "the simulation diverged:\nNaN in body 3";
    writer.append(failed);
  }
  const auto read = readSampleJournal(path, identity_);
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read.at(4).rows, trial(4, 3).rows);
  EXPECT_EQ(read.at(4).dropped, 0u);
  EXPECT_TRUE(read.at(1).rows.empty());
  EXPECT_EQ(read.at(1).dropped, 1u);
  EXPECT_EQ(read.at(2).error, "the simulation diverged: NaN in body 3");

  // Rewriting with the blocks read gives the same journal.
  { SampleJournalWriter again(path, identity_, read); }
  EXPECT_EQ(readSampleJournal(path, identity_).size(), 3u);
}

TEST_F(SampleJournal, DropsATornTail) {
  const fs::path path = dir_ / "s.csv.journal";
  {
    SampleJournalWriter writer(path, identity_, {});
    writer.append(trial(0, 2));
  }
  // A killed run: the records of a block without its trailer, then half a line.
  std::ofstream(path, std::ios::app) << trial(1, 2).rows[0] << "\n"
                                     << trial(1, 2).rows[1] << "\n"
                                     << "#trial 1 2";
  auto read = readSampleJournal(path, identity_);
  EXPECT_EQ(read.size(), 1u);
  EXPECT_TRUE(read.contains(0));
  // A trailer that disagrees with its block is not trusted either.
  { SampleJournalWriter writer(path, identity_, read); }
  std::ofstream(path, std::ios::app) << trial(3, 1).rows[0] << "\n#trial 3 2 0 ok\n";
  read = readSampleJournal(path, identity_);
  EXPECT_EQ(read.size(), 1u);
}

TEST_F(SampleJournal, RefusesAJournalOfAnotherExperiment) {
  const fs::path path = dir_ / "s.csv.journal";
  { SampleJournalWriter writer(path, identity_, {}); }
  JournalIdentity other = identity_;
  other.protocol = R"({"seed":2})";
  EXPECT_THROW((void)readSampleJournal(path, other), InputError);
  other = identity_;
  other.shard = parseShard("1/2");
  EXPECT_THROW((void)readSampleJournal(path, other), InputError);
  other = identity_;
  other.header += ",leg";
  EXPECT_THROW((void)readSampleJournal(path, other), InputError);
  std::ofstream(dir_ / "junk") << "hello\n";
  EXPECT_THROW((void)readSampleJournal(dir_ / "junk", identity_), InputError);
  EXPECT_THROW((void)readSampleJournal(dir_ / "none", identity_), InputError);
}

}  // namespace
}  // namespace foothold
