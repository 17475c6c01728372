// Walks in the simulator: straight on flat ground, levelling on a slope,
// falls and leaving the terrain as results, repeatability with a seed and
// replay of an unseeded run, the sensor-map and before-swing options, and
// the result files.
#include "foothold/harness/walk_run.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/trunk_pose.hpp"
#include "foothold/sim/simulation_yaml.hpp"
#include "foothold/terrain/rough_terrain.hpp"
#include "foothold/terrain/terrain_family.hpp"
#include "support/scratch_directory.hpp"

namespace foothold {
namespace {

// A plane z = tan(slope) · (position along `uphill_deg`); slope 0 is flat.
HeightGrid plane(double size, double slope_deg = 0.0, double uphill_deg = 0.0) {
  GridGeometry g;
  g.resolution = 0.005;
  g.rows = static_cast<int>(std::lround(size / g.resolution)) + 1;
  g.cols = g.rows;
  HeightGrid grid(g);
  const Eigen::Vector2d d(std::cos(uphill_deg * kRadiansPerDegree),
                          std::sin(uphill_deg * kRadiansPerDegree));
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j) {
      grid(i, j) = std::tan(slope_deg * kRadiansPerDegree) * cellCentre(g, {i, j}).dot(d);
    }
  }
  return grid;
}

WalkSetup setupFor(HeightGrid terrain, const std::string& path, std::uint64_t seed = 1) {
  WalkSetup s;
  s.terrain = std::move(terrain);
  s.path = parseWalkPath(path);
  s.seed = seed;
  return s;
}

// The basic walk, 0.5 m straight on flat ground: one test case, so
// that it runs once (ctest runs every test case in its own process).
TEST(WalkRunTest, WalksHalfAMetreStraightOnFlatGroundWithoutFallingOrSlipping) {
  const WalkResult r = runWalk(setupFor(plane(1.2), "forward 0.5"));
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.status, SimulationStatus::kRunning);
  EXPECT_GT(r.displacement, 0.45);
  EXPECT_LT(r.displacement, 0.55);
  EXPECT_LT(std::abs(r.heading_error), 3.0 * kRadiansPerDegree);
  EXPECT_LT(r.max_orientation_error, 3.0 * kRadiansPerDegree);
  EXPECT_EQ(r.steps_not_achievable, 0);
  EXPECT_EQ(r.unreachable_targets, 0);
  EXPECT_EQ(r.planner, "nominal");

  // Slippage is near zero. 13 body steps: every walking stance of every leg has a slip value.
  EXPECT_GE(r.slip_samples, 36);
  ASSERT_TRUE(std::isfinite(r.mean_slip));
  EXPECT_LT(r.mean_slip, 0.1);
  EXPECT_GE(r.mean_slip, 0.0);
  EXPECT_NEAR(r.total_slip, r.mean_slip * r.slip_samples, 1e-9);
  for (const StanceRecord& s : r.stances) {
    EXPECT_LE(s.start_time, s.end_time);
    if (!std::isfinite(s.slip)) continue;
    EXPECT_LT(s.slip, 0.3) << legName(s.leg) << " at " << s.start_time;
    EXPECT_NEAR(s.slip, s.slip_distance / s.intended_motion, 1e-12);
    EXPECT_TRUE(s.ground_contact);
    if (s.searched) {
      // Flat ground: the nominal cell has K1 = K2 = 0.
      EXPECT_NEAR(s.coefficients.k1, 0.0, 1e-12);
      EXPECT_NEAR(s.coefficients.k2, 0.0, 1e-12);
      EXPECT_LE(s.coefficients.k4, 0.5 * std::sqrt(2.0) * 0.005 + 1e-12);
      EXPECT_NEAR(s.target.z(), 0.0, 1e-12);
    }
  }

  // The trajectory is sampled at its rate.
  ASSERT_GT(r.trajectory.size(), 100u);
  EXPECT_DOUBLE_EQ(r.trajectory.front().time, 0.0);
  for (std::size_t k = 1; k + 1 < r.trajectory.size(); ++k) {
    EXPECT_NEAR(r.trajectory[k].time - r.trajectory[k - 1].time, 1.0 / 50.0, 1e-9);
  }
  EXPECT_NEAR(r.trajectory.back().time, r.sim_time, 1e-9);
  EXPECT_GE(r.distance, r.displacement);
}

TEST(WalkRunTest, WritesTheResultFiles) {
  const WalkSetup setup = setupFor(plane(0.8), "forward 0.08");
  const WalkResult result = runWalk(setup);
  const test_support::ScratchDirectory scratch;
  const std::filesystem::path& dir = scratch.path();
  writeWalkResults(result, setup, dir);
  std::ifstream summary_file(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(summary_file);
  for (const char* key : {"fell", "fall_time_s", "distance_m", "heading_error_deg",
                          "max_orientation_error_deg", "mean_slip", "total_slip", "stances",
                          "steps_not_achievable", "sim_time_s", "wall_time_s", "seed"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["fell"], false);
  EXPECT_TRUE(j["fall_time_s"].is_null());
  EXPECT_TRUE(j["fall_cause"].is_null());
  EXPECT_TRUE(j.contains("start_posture"));
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 1u);
  EXPECT_EQ(j["stances"].get<std::size_t>(), result.stances.size());
  EXPECT_NEAR(j["heading_error_deg"].get<double>(), result.heading_error / kRadiansPerDegree, 1e-9);

  auto lines = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
      out.push_back(line);
    return out;
  };
  const auto stances = lines(dir / "stances.csv");
  ASSERT_EQ(stances.size(), result.stances.size() + 1);
  EXPECT_EQ(stances[0].substr(0, 39), "leg,start_time,end_time,K1,K2,K3,K4,Q,s");
  const auto trajectory = lines(dir / "trajectory.csv");
  ASSERT_EQ(trajectory.size(), result.trajectory.size() + 1);
  auto columns = [](const std::string& line) {
    return static_cast<int>(std::count(line.begin(), line.end(), ',')) + 1;
  };
  EXPECT_EQ(columns(trajectory[0]), 7 + 4 * kLegCount);
  EXPECT_EQ(columns(trajectory[1]), 7 + 4 * kLegCount);
  EXPECT_EQ(columns(stances[0]), columns(stances[1]));
}

// The QuickStep engine profile (configs/simulation-quickstep.yaml: 20
// iterations at 1 ms) must walk the same walk as well, and repeatably.
TEST(WalkRunTest, TheQuickStepProfileWalksStraightWithoutSlippingAndRepeats) {
  WalkSetup setup = setupFor(plane(1.2), "forward 0.5", 3);
  setup.sim =
      loadSimulationParams(std::string(FOOTHOLD_SOURCE_DIR) + "/configs/simulation-quickstep.yaml");
  ASSERT_FALSE(setup.sim.direct_solver);
  const WalkResult r = runWalk(setup);
  EXPECT_TRUE(r.completed);
  EXPECT_FALSE(r.fell);
  EXPECT_GT(r.displacement, 0.45);
  EXPECT_LT(r.displacement, 0.55);
  EXPECT_LT(std::abs(r.heading_error), 3.0 * kRadiansPerDegree);
  EXPECT_LT(r.max_orientation_error, 3.0 * kRadiansPerDegree);
  EXPECT_GE(r.slip_samples, 36);
  ASSERT_TRUE(std::isfinite(r.mean_slip));
  EXPECT_LT(r.mean_slip, 0.1);
  for (const StanceRecord& s : r.stances) {
    if (!std::isfinite(s.slip)) continue;
    EXPECT_LT(s.slip, 0.3) << legName(s.leg) << " at " << s.start_time;
  }
  const WalkResult again = runWalk(setup);
  ASSERT_EQ(again.stances.size(), r.stances.size());
  EXPECT_EQ(again.mean_slip, r.mean_slip);
  EXPECT_EQ(again.sim_time, r.sim_time);
}

TEST(WalkRunTest, SeededWalksAreBitIdentical) {
  const WalkSetup setup = setupFor(plane(0.8), "forward 0.08", 5);
  const WalkResult a = runWalk(setup);
  const WalkResult b = runWalk(setup);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    ASSERT_EQ(a.trajectory[k].position, b.trajectory[k].position) << k;
    ASSERT_EQ(a.trajectory[k].yaw, b.trajectory[k].yaw) << k;
  }
  ASSERT_EQ(a.stances.size(), b.stances.size());
  for (std::size_t k = 0; k < a.stances.size(); ++k) {
    EXPECT_EQ(a.stances[k].slip_distance, b.stances[k].slip_distance);
  }
  EXPECT_EQ(a.mean_slip, b.mean_slip);
}

TEST(WalkRunTest, AnUnseededRunReportsItsSeedAndReplaysExactly) {
  WalkSetup setup = setupFor(plane(0.8), "forward 0.04");
  setup.seed.reset();
  const WalkResult first = runWalk(setup);
  EXPECT_FALSE(first.seeded);
  setup.seed = first.seed;
  const WalkResult replay = runWalk(setup);
  EXPECT_TRUE(replay.seeded);
  ASSERT_EQ(first.trajectory.size(), replay.trajectory.size());
  EXPECT_EQ(first.trajectory.back().position, replay.trajectory.back().position);
}

// Mean tilt √(roll² + pitch²) over the trajectory [rad].
double meanTilt(const WalkResult& r) {
  double sum = 0.0;
  for (const TrajectorySample& s : r.trajectory)
    sum += std::hypot(s.roll, s.pitch);
  return sum / static_cast<double>(r.trajectory.size());
}

TEST(WalkRunTest, ImuLevellingKeepsTheTrunkLevelOnASideSlope) {
  // Walking along a 10° slope that rises to the left, carrying a 1.1 kg
  // payload. The controller's kinematics alone put the trunk level; what
  // tilts it is what they cannot see: here the torque-limited servos of the
  // downhill legs giving under the load (without the payload the rigid legs
  // of the exact solver keep the tilt under 0.25° unlevelled: nothing to do).
  WalkSetup setup = setupFor(plane(1.0, 10.0, 90.0), "forward 0.2", 2);
  HexapodParams loaded = setup.model.params();
  loaded.trunk.mass += 1.1;
  setup.model = HexapodModel(loaded);
  // The levelling alone: the trunk-over-terrain rule would also raise the
  // trunk by the slope across its grown footprint and change the legs' load.
  setup.gait.trunk_terrain_clearance = 0.0;
  const WalkResult levelled = runWalk(setup);
  setup.gait.levelling_gain = 0.0;
  const WalkResult unlevelled = runWalk(setup);
  ASSERT_TRUE(levelled.completed);
  ASSERT_TRUE(unlevelled.completed);
  EXPECT_LT(levelled.max_orientation_error, 1.5 * kRadiansPerDegree);
  EXPECT_LT(meanTilt(levelled), 0.75 * meanTilt(unlevelled));
}

double meanPitchOfSecondHalf(const WalkResult& r) {
  double sum = 0.0;
  const std::size_t half = r.trajectory.size() / 2;
  for (std::size_t i = half; i < r.trajectory.size(); ++i)
    sum += r.trajectory[i].pitch;
  return sum / static_cast<double>(r.trajectory.size() - half);
}

TEST(WalkRunTest, PitchFollowingTheFootholdsTiltsTheTrunkWithAnIncline) {
  // Up a 10° incline: level by default, nose up by the incline with the
  // footholds' pitch followed in full (a negative pitch raises the nose).
  WalkSetup setup = setupFor(plane(1.2, 10.0, 0.0), "forward 0.3", 3);
  const WalkResult level = runWalk(setup);
  setup.gait.pitch_follows_footholds = 1.0;
  const WalkResult following = runWalk(setup);
  ASSERT_TRUE(level.completed);
  ASSERT_TRUE(following.completed);
  EXPECT_LT(std::abs(meanPitchOfSecondHalf(level)), 1.5 * kRadiansPerDegree);
  EXPECT_NEAR(meanPitchOfSecondHalf(following), -10.0 * kRadiansPerDegree, 2.5 * kRadiansPerDegree);
}

TEST(WalkRunTest, PitchFollowingTheStepsOnlyKeepsAnInclineLevelAndTiltsUpStairs) {
  // The ground under each foot explains an incline's pitch, so following
  // only the steps keeps the trunk level there...
  WalkSetup incline = setupFor(plane(1.2, 10.0, 0.0), "forward 0.3", 3);
  incline.gait.pitch_follows_footholds = 1.0;
  incline.gait.pitch_steps_only = true;
  const WalkResult on_incline = runWalk(incline);
  ASSERT_TRUE(on_incline.completed);
  EXPECT_LT(std::abs(meanPitchOfSecondHalf(on_incline)), 1.5 * kRadiansPerDegree);
  // ...while up a flight of steps (level treads) the nose goes up.
  const FamilyScene scene = generateFamilyScene(TerrainFamily::kStairs, 2);
  WalkSetup stairs = setupFor(scene.heights, "forward 0.4", 2);
  stairs.start = scene.start;
  const WalkResult level = runWalk(stairs);
  stairs.gait.pitch_follows_footholds = 1.0;
  stairs.gait.pitch_steps_only = true;
  const WalkResult following = runWalk(stairs);
  ASSERT_TRUE(level.completed);
  ASSERT_TRUE(following.completed);
  EXPECT_LT(meanPitchOfSecondHalf(following),
            meanPitchOfSecondHalf(level) - 2.0 * kRadiansPerDegree)
      << "level " << meanPitchOfSecondHalf(level) / kRadiansPerDegree << " deg, following "
      << meanPitchOfSecondHalf(following) / kRadiansPerDegree << " deg";
}

TEST(WalkRunTest, WalkingOffACliffIsAFallNotAnError) {
  HeightGrid terrain = plane(1.0);
  for (int i = 0; i < terrain.rows(); ++i) {
    for (int j = 0; j < terrain.cols(); ++j) {
      if (cellCentre(terrain.geometry(), {i, j}).x() > 0.45) terrain(i, j) = -0.3;
    }
  }
  const WalkResult r = runWalk(setupFor(std::move(terrain), "forward 0.5"));
  EXPECT_TRUE(r.fell);
  EXPECT_TRUE(isFall(r.status));
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(std::isfinite(r.fall_time));
  EXPECT_NEAR(r.fall_time, r.sim_time, 1e-12);
  // Every fall has a cause, at the time of the fall.
  EXPECT_NE(r.fall_cause.kind, FallCauseKind::kNone);
  EXPECT_FALSE(r.fall_cause.body_part.empty());
  EXPECT_DOUBLE_EQ(r.fall_cause.time, r.fall_time);
  EXPECT_FALSE(r.fall_cause.detail.empty());
}

TEST(WalkRunTest, ATiltedStanceIsATipOverInTheSummary) {
  // A fall limit of 0.1° makes the gait's own sway a tip-over.
  WalkSetup setup = setupFor(plane(1.2), "forward 0.3");
  setup.sim.fall_angle = 0.1 * kRadiansPerDegree;
  const WalkResult r = runWalk(setup);
  ASSERT_TRUE(r.fell);
  EXPECT_EQ(r.status, SimulationStatus::kFellTilt);
  EXPECT_EQ(r.fall_cause.kind, FallCauseKind::kTipOver);
  EXPECT_EQ(r.fall_cause.body_part, "trunk");
  EXPECT_EQ(r.fall_cause.leg, -1);
  const test_support::ScratchDirectory scratch;
  const std::filesystem::path& dir = scratch.path();
  writeWalkResults(r, setup, dir);
  std::ifstream summary_file(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(summary_file);
  EXPECT_EQ(j["fall_cause"]["class"], "tip_over");
  EXPECT_EQ(j["fall_cause"]["body_part"], "trunk");
  EXPECT_TRUE(j["fall_cause"]["leg"].is_null());
  EXPECT_NEAR(j["fall_cause"]["time_s"].get<double>(), j["fall_time_s"].get<double>(), 1e-12);
}

TEST(WalkRunTest, StartsOnSteppingStonesWithItsFeetOnTheStones) {
  // The start posture chooses its footholds with the run's planner: over
  // deep stepping stones the heuristic keeps every foot on a stone top.
  const FamilyScene scene = generateFamilyScene(TerrainFamily::kStonesDeep, 3);
  WalkSetup setup = setupFor(scene.heights, "forward 0.04");
  setup.start = scene.start;
  setup.planner = parsePlannerSpec("heuristic");
  const WalkResult r = runWalk(setup);
  double floor = 0.0;  // the gaps' floor, 3 cm or more below every stone top
  for (double z : scene.heights.values())
    floor = std::min(floor, z);
  ASSERT_LT(floor, -0.04);
  int start_stances = 0;
  for (const StanceRecord& s : r.stances) {
    if (s.searched) continue;
    ++start_stances;
    EXPECT_GT(s.target.z(), floor + 0.02) << legName(s.leg) << " stands in a gap";
  }
  EXPECT_EQ(start_stances, kLegCount);
  EXPECT_FALSE(r.fell);
}

TEST(WalkRunTest, LeavingTheTerrainEndsTheWalkWithAClearResult) {
  const WalkResult r = runWalk(setupFor(plane(0.6), "forward 0.5"));
  EXPECT_EQ(r.status, SimulationStatus::kLeftTerrain);
  EXPECT_FALSE(r.fell);
  EXPECT_FALSE(r.completed);
  EXPECT_GT(r.displacement, 0.02);
}

TEST(WalkRunTest, WalksWithTheSensorMapAndWithBeforeSwingSelection) {
  WalkSetup sensor = setupFor(plane(1.0), "forward 0.12", 3);
  sensor.map_source = MapSource::kSensor;
  const WalkResult a = runWalk(sensor);
  EXPECT_TRUE(a.completed);
  EXPECT_FALSE(a.fell);
  WalkSetup before = setupFor(plane(1.0), "forward 0.12", 3);
  before.gait.select_at = FootholdTiming::kBeforeSwing;
  before.planner = parsePlannerSpec("heuristic");
  const WalkResult b = runWalk(before);
  EXPECT_TRUE(b.completed);
  EXPECT_FALSE(b.fell);
  EXPECT_EQ(b.planner, "heuristic");
  EXPECT_EQ(b.steps_not_achievable, 0);
}

// The stripe falls 0.3 m ahead of the trunk: put down by hand, the robot
// has not seen the ground of its first strides, and the planner, which
// refuses unknown cells, finds no foothold there. The approach scan maps it.
TEST(WalkRunTest, TheApproachScanMapsTheGroundOfTheFirstStridesOnTheSensorMap) {
  GridGeometry g;
  g.resolution = 0.01;
  g.rows = 81;
  g.cols = 101;
  WalkSetup setup = setupFor(generateRoughTerrain(g, RoughTerrainParams{}, 4), "forward 0.3");
  setup.map_source = MapSource::kSensor;
  setup.planner = parsePlannerSpec("heuristic");
  setup.start = Eigen::Vector3d(0.4, 0.4, 0.0);
  setup.approach_scan = 0.0;
  const WalkResult by_hand = runWalk(setup);
  setup.approach_scan = kDefaultApproachScan;
  const WalkResult approached = runWalk(setup);
  ASSERT_TRUE(by_hand.completed);
  ASSERT_TRUE(approached.completed);
  int searched = 0;
  for (const StanceRecord& s : approached.stances)
    searched += s.searched ? 1 : 0;
  ASSERT_GT(searched, 12);
  EXPECT_GE(by_hand.steps_not_achievable, 6);  // at least the first stride of each tripod
  EXPECT_LE(20 * approached.steps_not_achievable, searched);  // at most 5 %
}

// A raised stop ends the walk within the step: stopped, not completed.
TEST(WalkRunTest, AStopEndsTheWalkAtOnce) {
  WalkSetup setup = setupFor(plane(1.0), "forward 0.3");
  const std::atomic<bool> stop{true};
  setup.stop = &stop;
  const WalkResult r = runWalk(setup);
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.completed);
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.sim_time, 0.05);
}

TEST(WalkRunTest, RejectsBadSetups) {
  WalkSetup s = setupFor(plane(0.6), "forward 0.1");
  s.path.clear();
  EXPECT_THROW((void)runWalk(s), InputError);
  s = setupFor(plane(0.6), "forward 0.1");
  s.terrain(3, 3) = std::nan("");
  EXPECT_THROW((void)runWalk(s), InputError);
  s = setupFor(plane(0.6), "forward 0.1");
  s.start = Eigen::Vector3d(0.01, 0.3, 0.0);  // feet off the terrain
  EXPECT_THROW((void)runWalk(s), InputError);
  for (double approach : {-0.1, std::nan(""), kMaxApproachScan * 2}) {
    s = setupFor(plane(0.6), "forward 0.1");
    s.approach_scan = approach;
    EXPECT_THROW((void)runWalk(s), InputError) << approach;
  }
  EXPECT_THROW((void)parsePlannerSpec("clever"), InputError);
  EXPECT_THROW((void)parsePlannerSpec("/nonexistent/surface.json"), InputError);
  EXPECT_THROW((void)parseMapSource("lidar"), InputError);
}

}  // namespace
}  // namespace foothold
