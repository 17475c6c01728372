// Collections end to end in the simulator, on small protocols: the samples,
// their columns, determinism for any number of jobs, interruption and
// resumption, shards merged back into the whole.
#include "foothold/harness/sample_collection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "foothold/core/error.hpp"
#include "foothold/features/terrain_descriptors.hpp"
#include "foothold/harness/sample_collector.hpp"
#include "foothold/harness/sample_journal.hpp"
#include "foothold/learning/sample_set.hpp"
#include "support/collection_test_support.hpp"

namespace foothold {
namespace {

namespace fs = std::filesystem;

using testing_support::readFile;
using testing_support::ScratchDirectory;
using testing_support::smallPrimitiveProtocol;
using testing_support::smallRandomProtocol;

class SampleCollection : public ScratchDirectory {
 protected:
  CollectionSummary collect(const CollectionProtocol& protocol, const fs::path& out, int jobs,
                            const std::string& shard = "1/1", bool resume = false,
                            std::size_t stop_after = 0) {
    CollectionOptions options;
    options.out = out;
    options.jobs = jobs;
    options.shard = parseShard(shard);
    options.resume = resume;
    options.stop_after = stop_after;
    return collectSamples(protocol, options);
  }
};

TEST_F(SampleCollection, RandomStrategyGivesOneSamplePerSearchedStanceWithItsOrigin) {
  const CollectionProtocol protocol = smallRandomProtocol(2);
  const CollectionSummary s = collect(protocol, dir_ / "r.csv", 1);
  ASSERT_TRUE(s.complete);
  EXPECT_EQ(s.trials, 2u);
  EXPECT_EQ(s.ran, 2u);
  EXPECT_TRUE(s.failed_trials.empty());
  // Three body steps + the half step: every leg takes two searched stances.
  EXPECT_GE(s.samples, 2u * 6u);

  const SampleSet set = loadSampleSet(dir_ / "r.csv", {CoefficientId::kK1, CoefficientId::kK2,
                                                       CoefficientId::kK3, CoefficientId::kK4});
  ASSERT_EQ(set.size(), s.samples);
  std::vector<std::string> expected{
      "trial",    "leg",      "stance",        "terrain_seed",     "run_seed",        "target_x",
      "target_y", "target_z", "slip_distance", "sliding_distance", "intended_motion", "fell"};
  // Then the terrain descriptors of the cell, in their fixed order, the
  // nominal foothold and the cell's height above the nominal one's.
  for (std::string_view name : descriptorNames())
    expected.emplace_back(name);
  for (const char* name : {"nominal_x", "nominal_y", "height_above_nominal"})
    expected.emplace_back(name);
  EXPECT_EQ(set.label_names, expected);
  for (const Sample& sample : set.samples) {
    EXPECT_GE(sample.slip, 0.0);
    EXPECT_LT(sample.slip, 5.0);
    EXPECT_GE(sample.k.k2, std::abs(sample.k.k1) - 1e-12);  // |Σ d| ≤ Σ |d|
    // A random cell of the 15 × 15 window: within 7 cells of the nominal one.
    EXPECT_LE(sample.k.k4, 7.0 * 0.005 * std::sqrt(2.0) + 0.005);
  }
  const SampleFileInfo info = readSampleSidecar(dir_ / "r.csv");
  EXPECT_EQ(info.protocol, protocolDescription(protocol));
  EXPECT_FALSE(fs::exists(sampleJournalPath(dir_ / "r.csv")));
}

TEST_F(SampleCollection, PrimitiveStrategyPutsOneTripodOnThePrimitive) {
  const CollectionProtocol protocol = smallPrimitiveProtocol(PrimitiveKind::kHill, 0.03, 0.0);
  const SampleCollector collector(protocol);
  // The primitives sit at the first footholds of the flat-ground gait: ahead
  // of the standing feet, on the side of their leg.
  for (int leg = 0; leg < kLegCount; ++leg) {
    const Eigen::Vector2d c = collector.primitiveCentres()[static_cast<std::size_t>(leg)];
    EXPECT_TRUE(c.allFinite());
    EXPECT_EQ(c.y() > 0.4, isLeftLeg(leg)) << legName(leg);
  }
  const TrialSamples t0 = collector.run(0);
  EXPECT_TRUE(t0.error.empty()) << t0.error;
  EXPECT_EQ(t0.rows.size() + t0.dropped, 3u);
  // The stamped terrain of trial 1 (tripod 1) is raised under tripod 1 only.
  const WalkSetup setup = collector.trialSetup(1);
  for (int leg = 0; leg < kLegCount; ++leg) {
    const Eigen::Vector2d c = collector.primitiveCentres()[static_cast<std::size_t>(leg)];
    const double z = setup.terrain.at(*cellContaining(setup.terrain.geometry(), c));
    EXPECT_NEAR(z, tripodGroupOf(leg) == 1 ? 0.03 : 0.0, 1e-9) << legName(leg);
  }

  const CollectionSummary s = collect(protocol, dir_ / "p.csv", 2);
  ASSERT_TRUE(s.complete);
  EXPECT_EQ(s.trials, 2u);
  EXPECT_EQ(s.samples + s.dropped, 6u);
  const SampleSet set = loadSampleSet(dir_ / "p.csv", {CoefficientId::kK1, CoefficientId::kK2});
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(
        std::find(set.label_names.begin(), set.label_names.end(), name) - set.label_names.begin());
  };
  const std::size_t u = column("offset_u"), v = column("offset_v"), kind = column("primitive");
  ASSERT_LT(v, set.label_names.size());
  const std::size_t width = set.label_names.size();
  for (std::size_t r = 0; r < set.size(); ++r) {
    EXPECT_EQ(set.labels[r * width + kind], "hill");
    const double du = std::stod(set.labels[r * width + u]);
    const double dv = std::stod(set.labels[r * width + v]);
    EXPECT_LE(std::hypot(du, dv), protocol.primitives.footprint_radius);
  }
}

TEST_F(SampleCollection, SameSamplesWithOneOrTwoJobs) {
  CollectionProtocol protocol = smallRandomProtocol(2);
  protocol.random.distance = 0.08;
  ASSERT_TRUE(collect(protocol, dir_ / "j1.csv", 1).complete);
  ASSERT_TRUE(collect(protocol, dir_ / "j2.csv", 2).complete);
  EXPECT_EQ(readFile(dir_ / "j1.csv"), readFile(dir_ / "j2.csv"));
  EXPECT_EQ(readFile(sampleSidecarPath(dir_ / "j1.csv")),
            readFile(sampleSidecarPath(dir_ / "j2.csv")));
  // Another seed, other samples.
  CollectionProtocol other = protocol;
  other.seed = 8;
  other.trials = 1;
  ASSERT_TRUE(collect(other, dir_ / "s8.csv", 1).complete);
  EXPECT_NE(readFile(dir_ / "j1.csv").substr(0, 400), readFile(dir_ / "s8.csv").substr(0, 400));

  // An interrupted run, a torn journal, then --resume: the uninterrupted file.
  const fs::path out = dir_ / "resumed.csv";
  const CollectionSummary stopped = collect(protocol, out, 1, "1/1", false, 1);
  EXPECT_FALSE(stopped.complete);
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(sampleJournalPath(out)));
  std::ofstream(sampleJournalPath(out), std::ios::app) << "0.1,0.2,3,0.0,0.05,3,LF";
  EXPECT_THROW((void)collect(protocol, out, 2), InputError);  // no --resume: refused
  const CollectionSummary resumed = collect(protocol, out, 2, "1/1", true);
  ASSERT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.resumed, stopped.ran);
  EXPECT_EQ(resumed.resumed + resumed.ran, 2u);
  EXPECT_EQ(readFile(out), readFile(dir_ / "j1.csv"));
  EXPECT_EQ(readFile(sampleSidecarPath(out)), readFile(sampleSidecarPath(dir_ / "j1.csv")));
  EXPECT_FALSE(fs::exists(sampleJournalPath(out)));

  // Shards merged back: the same file again.
  std::vector<fs::path> parts;
  for (const char* shard : {"2/2", "1/2"}) {
    const fs::path part = dir_ / ("shard" + std::string(1, shard[0]) + ".csv");
    const CollectionSummary s = collect(protocol, part, 1, shard);
    ASSERT_TRUE(s.complete);
    EXPECT_EQ(s.trials, 1u);  // trial k − 1
    parts.push_back(part);
  }
  (void)mergeSampleFiles(parts, dir_ / "merged.csv");
  EXPECT_EQ(readFile(dir_ / "merged.csv"), readFile(dir_ / "j1.csv"));
  EXPECT_EQ(readFile(sampleSidecarPath(dir_ / "merged.csv")),
            readFile(sampleSidecarPath(dir_ / "j1.csv")));
}

TEST_F(SampleCollection, RefusesAResumeOfAnotherProtocol) {
  const fs::path out = dir_ / "a.csv";
  CollectionProtocol protocol = smallRandomProtocol(2);
  protocol.random.distance = 0.08;
  ASSERT_FALSE(collect(protocol, out, 1, "1/1", false, 1).complete);
  CollectionProtocol other = protocol;
  other.seed = 99;
  EXPECT_THROW((void)collect(other, out, 1, "1/1", true), InputError);
  EXPECT_THROW((void)collect(protocol, out, 1, "1/2", true), InputError);
}

// A complete block of a trial the protocol does not have (an edited or
// corrupt journal) would put its rows into the result: refused.
TEST_F(SampleCollection, RefusesAResumedJournalHoldingATrialOutsideTheShard) {
  const fs::path out = dir_ / "a.csv";
  CollectionProtocol protocol = smallRandomProtocol(2);
  protocol.random.distance = 0.08;
  ASSERT_FALSE(collect(protocol, out, 1, "1/1", false, 1).complete);
  std::ofstream(sampleJournalPath(out), std::ios::app) << "#trial 7 0 0 ok\n";
  try {
    (void)collect(protocol, out, 1, "1/1", true);
    ADD_FAILURE() << "a journal with trial 7 of 2 was resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trial 7"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace foothold
