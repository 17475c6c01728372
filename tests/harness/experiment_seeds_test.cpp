// Trial seeds: a pure function of (base, stream, index), SplitMix64 at heart.
#include "foothold/harness/experiment_seeds.hpp"

#include <gtest/gtest.h>

#include <set>

namespace foothold {
namespace {

TEST(ExperimentSeeds, MixSeedIsTheSplitMix64Step) {
  // The first output of SplitMix64 from state 0 and from state 1 (reference values
  // of the published algorithm).
  EXPECT_EQ(mixSeed(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mixSeed(1), 0x910a2dec89025cc1ULL);
}

TEST(ExperimentSeeds, DerivedSeedsDependOnBaseStreamAndIndexOnly) {
  EXPECT_EQ(deriveSeed(1, SeedStream::kCollectionRun, 5),
            deriveSeed(1, SeedStream::kCollectionRun, 5));
  std::set<std::uint64_t> seen;
  for (std::uint64_t base : {0ULL, 1ULL, 2ULL}) {
    for (SeedStream stream : {SeedStream::kCollectionTerrain, SeedStream::kCollectionRun,
                              SeedStream::kEvaluationTerrain, SeedStream::kEvaluationRun}) {
      for (std::uint64_t index = 0; index < 50; ++index) {
        seen.insert(deriveSeed(base, stream, index));
      }
    }
  }
  EXPECT_EQ(seen.size(), 3u * 4u * 50u);  // no collision between neighbours
}

}  // namespace
}  // namespace foothold
