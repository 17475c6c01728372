// Memory over many walks in one process: a program that walks again and
// again (a data collection, a benchmark, a robot's day) must not grow. The
// resident set after 1000 walks, alternating the true and the sensor map,
// must stay within a few MiB of what it was after the first 100 (when every
// allocator pool and cache has reached its size). Not built under
// AddressSanitizer, whose quarantine of freed memory grows the resident set
// by design; LeakSanitizer checks that build for leaks instead.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstddef>
#include <fstream>
#include <iostream>

#include "foothold/harness/walk_run.hpp"

#if !defined(__SANITIZE_ADDRESS__)

namespace foothold {
namespace {

std::size_t residentBytes() {
  std::ifstream in("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  in >> size >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

TEST(WalkMemory, TheResidentSetDoesNotGrowOverAThousandWalks) {
  GridGeometry g;
  g.resolution = 0.01;
  g.rows = 61;
  g.cols = 61;
  WalkSetup setup;
  setup.terrain = HeightGrid(g, 0.0);
  setup.path = parseWalkPath("forward 0.02");
  setup.record_trajectory = false;
  std::size_t after_warm_up = 0;
  constexpr int kWalks = 1000, kWarmUp = 100;
  for (int w = 0; w < kWalks; ++w) {
    setup.seed = static_cast<std::uint64_t>(w + 1);
    setup.map_source = w % 2 == 0 ? MapSource::kTruth : MapSource::kSensor;
    const WalkResult r = runWalk(setup);
    ASSERT_TRUE(r.completed) << "walk " << w;
    if (w + 1 == kWarmUp) after_warm_up = residentBytes();
  }
  const std::size_t at_end = residentBytes();
  constexpr std::size_t kMiB = 1024 * 1024;
  std::cout << "resident set: " << after_warm_up / 1024 << " KiB after " << kWarmUp << " walks, "
            << at_end / 1024 << " KiB after " << kWalks << '\n';
  EXPECT_LT(at_end, after_warm_up + 4 * kMiB)
      << "resident " << after_warm_up / kMiB << " MiB after " << kWarmUp << " walks, "
      << at_end / kMiB << " MiB after " << kWalks;
}

}  // namespace
}  // namespace foothold

#endif
