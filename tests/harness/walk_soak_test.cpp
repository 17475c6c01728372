// Soak: random walks over everything a user may choose within the
// documented ranges (terrain family and scene, planner, map source, walk
// seed, gait parameters), each checked for the results a walk promises:
// it returns (a watchdog on wall time), a divergence is a SimulationError
// (the command line's exit 3), a start where the robot cannot stand is a
// StartPoseError, and every summary is consistent (finite numbers, a fall
// time exactly when it fell, the mean slip the total over the stances).
// FOOTHOLD_SOAK_WALKS sets the count (default 12 for the test suite;
// docs/reliability.md records a longer run) and FOOTHOLD_SOAK_SEED the draw.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <thread>

#include "foothold/control/standing_pose.hpp"
#include "foothold/core/error.hpp"
#include "foothold/harness/walk_run.hpp"
#include "foothold/terrain/terrain_family.hpp"

namespace foothold {
namespace {

std::uint64_t environmentNumber(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  return text == nullptr ? fallback : std::strtoull(text, nullptr, 10);
}

// The documented consistency of one walk's result; empty when it holds.
std::string inconsistency(const WalkResult& r) {
  for (double v : {r.total_slip, r.distance, r.sim_time, r.heading_error, r.max_orientation_error})
    if (!std::isfinite(v)) return "a non-finite summary number";
  if (r.slip_samples > 0 && !std::isfinite(r.mean_slip)) return "a non-finite mean slip";
  if (r.slip_samples > 0 &&
      std::abs(r.mean_slip * r.slip_samples - r.total_slip) > 1e-9 * (1.0 + r.total_slip))
    return "the mean slip is not the total over the stances";
  if (r.fell != std::isfinite(r.fall_time)) return "a fall time without a fall, or no fall time";
  if (r.fell && r.fall_time > r.sim_time + 1e-9) return "a fall after the end";
  if (r.fell && r.completed) return "completed and fell";
  if (r.steps_not_achievable < 0 || r.distance < 0.0) return "a negative count or distance";
  return {};
}

TEST(WalkSoak, RandomWalksWithinTheDocumentedRangesKeepTheirPromises) {
  const std::uint64_t walks = environmentNumber("FOOTHOLD_SOAK_WALKS", 12);
  std::mt19937_64 rng(environmentNumber("FOOTHOLD_SOAK_SEED", 1));
  const char* planners[] = {"nominal", "random", "heuristic", "learned"};
  std::map<std::string, int> outcomes;
  for (std::uint64_t w = 0; w < walks; ++w) {
    const TerrainFamily family = kAllTerrainFamilies[rng() % kAllTerrainFamilies.size()];
    const std::uint64_t scene_seed = rng() % 1000 + 1;
    FamilyScene scene = generateFamilyScene(family, scene_seed);
    WalkSetup setup;
    setup.terrain = std::move(scene.heights);
    setup.start = scene.start;
    setup.path = parseWalkPath(scene.path);
    const char* planner = planners[rng() % 4];
    setup.planner = parsePlannerSpec(planner);
    setup.map_source = rng() % 2 == 0 ? MapSource::kTruth : MapSource::kSensor;
    setup.seed = rng();
    setup.record_trajectory = false;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    setup.gait.step_length = 0.02 + 0.05 * unit(rng);   // within (0, 0.1]
    setup.gait.cycle_time = 0.7 + 1.3 * unit(rng);      // within (0.1, 10]
    setup.gait.step_height = 0.015 + 0.02 * unit(rng);  // within (0, 0.1]
    const std::string what =
        std::string(toString(family)) + " scene " + std::to_string(scene_seed) + ", " + planner +
        ", " + std::string(toString(setup.map_source)) + " map, walk " + std::to_string(w);
    // The walk runs on its own thread so that a hang is reported, not waited for.
    std::packaged_task<WalkResult()> task([&setup] { return runWalk(setup); });
    std::future<WalkResult> future = task.get_future();
    std::thread worker(std::move(task));
    // A walk runs at tens of times real time; even a 20-fold slowdown of the
    // slowest (a sanitizer build) stays well within this.
    constexpr auto kWatchdog = std::chrono::minutes(5);
    if (future.wait_for(kWatchdog) == std::future_status::timeout) {
      std::cerr << "soak: walk " << w << " (" << what << ") did not return within 5 min\n";
      std::abort();
    }
    worker.join();
    try {
      const WalkResult r = future.get();
      const std::string problem = inconsistency(r);
      EXPECT_TRUE(problem.empty()) << what << ": " << problem;
      outcomes[r.fell ? "fell" : r.completed ? "completed" : "ended early"]++;
    } catch (const StartPoseError&) {
      outcomes["start failed"]++;
    } catch (const SimulationError&) {
      outcomes["diverged"]++;
    }
  }
  std::cout << "soak: " << walks << " walks:";
  for (const auto& [outcome, count] : outcomes)
    std::cout << ' ' << outcome << ' ' << count;
  std::cout << '\n';
}

}  // namespace
}  // namespace foothold
