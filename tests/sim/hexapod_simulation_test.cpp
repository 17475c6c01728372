// Physical properties of the simulated robot: the servos track their
// references with the kinematics' sign convention and dead band, the bodies
// agree with the forward kinematics, the robot stands without drifting, the
// IMU is noisy as specified, falls and leaving the terrain end a run,
// divergence is an error, and seeded runs are bit-identical — also in
// parallel threads.
#include "foothold/sim/hexapod_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <vector>

#include "foothold/control/standing_pose.hpp"
#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/leg_kinematics.hpp"
#include "foothold/robot/trunk_pose.hpp"
#include "foothold/sim/ode_runtime.hpp"

namespace foothold {
namespace {

constexpr double kTrunkHeight = 0.04;

HeightGrid flat(double size = 0.6) {
  GridGeometry g;
  g.resolution = 0.005;
  g.rows = static_cast<int>(std::lround(size / g.resolution)) + 1;
  g.cols = g.rows;
  return HeightGrid(g, 0.0);
}

Eigen::Vector2d centreOf(const HeightGrid& grid) {
  return grid.geometry().origin + 0.5 * grid.geometry().extent() -
         0.5 * Eigen::Vector2d::Constant(grid.resolution());
}

// Places the robot standing at the terrain's centre; returns the standing joints.
StandingPose stand(HexapodSimulation& sim, double yaw = 0.0) {
  const StandingPose pose = standingPose(
      sim.model(), [&sim](const Eigen::Vector2d& xy) { return sim.surfaceHeight(xy); },
      centreOf(sim.terrain()), yaw, kTrunkHeight, 0.0005);
  sim.place(pose.trunk_pose, pose.joints);
  return pose;
}

RobotCommand hold(const StandingPose& pose) {
  RobotCommand c;
  c.joint_targets = pose.joints;
  return c;
}

void run(HexapodSimulation& sim, const RobotCommand& command, double seconds) {
  const auto steps = static_cast<int>(std::lround(seconds / sim.params().time_step));
  for (int k = 0; k < steps && sim.status() == SimulationStatus::kRunning; ++k)
    sim.step(command);
}

TEST(HexapodSimulationTest, ServosTrackReferencesWithTheKinematicsSign) {
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, 1);
  const StandingPose pose = stand(sim);
  RobotCommand command = hold(pose);
  run(sim, command, 0.3);
  const Eigen::Vector3d foot_before = sim.truth().foot_centre[kLegLF];
  // Lift the left front leg (femur up) and swing it forward (coxa +).
  command.joint_targets[kLegLF][kJointCoxa] += 10.0 * kRadiansPerDegree;
  command.joint_targets[kLegLF][kJointFemur] += 15.0 * kRadiansPerDegree;
  run(sim, command, 0.5);
  ASSERT_EQ(sim.status(), SimulationStatus::kRunning);
  const LegAngles& measured = sim.truth().joint_angles[kLegLF];
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(measured[j], command.joint_targets[kLegLF][j], 1.5 * kRadiansPerDegree)
        << "joint " << j;
  }
  const Eigen::Vector3d foot_after = sim.truth().foot_centre[kLegLF];
  EXPECT_GT(foot_after.z() - foot_before.z(), 0.01);
  EXPECT_GT(foot_after.x() - foot_before.x(), 0.01);
  EXPECT_FALSE(sim.truth().foot_contact[kLegLF]);
}

TEST(HexapodSimulationTest, DeadBandStopsTheServoShortOfItsReference) {
  HexapodParams params;
  params.servo_error.dead_band = 2.0 * kRadiansPerDegree;
  params.servo_error.reference_noise = 0.0;
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(params), terrain, SimulationParams{}, 1);
  const StandingPose pose = stand(sim);
  RobotCommand command = hold(pose);
  command.joint_targets[kLegLM][kJointFemur] += 20.0 * kRadiansPerDegree;  // lift LM into the air
  run(sim, command, 0.5);
  const double lifted = sim.truth().joint_angles[kLegLM][kJointFemur];
  // Within the dead band of the new reference the servo does not act: the
  // joint does not move towards it (under the leg's weight it may creep
  // down, by less than the rest of the band, until the servo catches it).
  command.joint_targets[kLegLM][kJointFemur] = lifted + 1.5 * kRadiansPerDegree;
  run(sim, command, 0.3);
  const double held = sim.truth().joint_angles[kLegLM][kJointFemur];
  EXPECT_LT(held, lifted + 0.05 * kRadiansPerDegree);
  EXPECT_GT(held, lifted - 0.55 * kRadiansPerDegree);
  // Beyond it: the joint moves and stops one dead band short.
  command.joint_targets[kLegLM][kJointFemur] = lifted + 6.0 * kRadiansPerDegree;
  run(sim, command, 0.3);
  EXPECT_NEAR(sim.truth().joint_angles[kLegLM][kJointFemur], lifted + 4.0 * kRadiansPerDegree,
              0.2 * kRadiansPerDegree);
}

TEST(HexapodSimulationTest, BodiesAgreeWithTheForwardKinematics) {
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, 3);
  const StandingPose pose = stand(sim, 0.4);
  run(sim, hold(pose), 0.5);
  const SimulationTruth& t = sim.truth();
  double load = 0.0;
  int in_contact = 0;
  for (int l = 0; l < kLegCount; ++l) {
    const auto ls = static_cast<std::size_t>(l);
    const Eigen::Vector3d fk = t.trunk_pose * legFK(sim.model(), l, t.joint_angles[ls]);
    // Joint constraints are slightly soft (ERP/CFM): sub-millimetre gaps.
    EXPECT_LT((fk - t.foot_centre[ls]).norm(), 2e-3) << legName(l);
    if (!t.foot_contact[ls]) continue;
    // A foot on flat ground: its centre one radius above the contact point.
    EXPECT_NEAR(t.foot_centre[ls].z() - t.contact_point[ls].z(), sim.model().leg().foot.radius,
                1e-3);
    EXPECT_GE(t.contact_force[ls].z(), -1e-9) << legName(l);  // contacts push, never pull
    load += t.contact_force[ls].z();
    ++in_contact;
  }
  // Six rigid legs on flat ground are statically indeterminate: with the
  // exact solver the servos' dead band decides which feet carry the trunk
  // (one may carry nothing), but together they carry the robot's weight.
  EXPECT_GE(in_contact, 3);
  EXPECT_NEAR(load, sim.model().totalMass() * 9.81, 0.15 * sim.model().totalMass() * 9.81);
}

// Standing, the servos' reference noise and dead band jiggle the six legs
// against each other, and the trunk wanders by a few millimetres (the exact
// direct solver shows 1–4 mm after 2 s, QuickStep 0.6 mm after 2 s and 3 mm
// after 12 s). Drifting would be a wander that keeps growing: over 12 s the
// trunk must stay within 6 mm and 1.5° of yaw of where it settled, and its
// height and tilt must hold.
TEST(HexapodSimulationTest, StandsWithoutDrifting) {
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, 5);
  const StandingPose pose = stand(sim);
  run(sim, hold(pose), 0.3);  // settle onto the ground
  const Eigen::Isometry3d settled = sim.truth().trunk_pose;
  for (int k = 1; k <= 6; ++k) {
    run(sim, hold(pose), 2.0);
    ASSERT_EQ(sim.status(), SimulationStatus::kRunning);
    const Eigen::Isometry3d now = sim.truth().trunk_pose;
    EXPECT_LT((now.translation() - settled.translation()).head<2>().norm(), 6e-3) << 2 * k << " s";
    EXPECT_NEAR(now.translation().z(), settled.translation().z(), 1e-3) << 2 * k << " s";
    const RollPitchYaw a = rollPitchYaw(now.linear());
    EXPECT_LT(std::abs(a.yaw), 1.5 * kRadiansPerDegree) << 2 * k << " s";
    EXPECT_LT(tiltMagnitude(a), 0.5 * kRadiansPerDegree) << 2 * k << " s";
  }
  EXPECT_NEAR(sim.truth().trunk_pose.translation().z(), sim.model().trunkOriginHeight(kTrunkHeight),
              4e-3);
  for (bool contact : sim.truth().foot_contact)
    EXPECT_TRUE(contact);
}

TEST(HexapodSimulationTest, ImuReportsTiltWithTheModelsNoise) {
  const HeightGrid terrain = flat();
  const HexapodModel model;
  HexapodSimulation sim(model, terrain, SimulationParams{}, 11);
  const StandingPose pose = stand(sim);
  const RobotCommand command = hold(pose);
  double sum = 0.0, sum2 = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    sim.step(command);
    const double e = sim.sensors().imu_roll - sim.truth().roll;
    sum += e;
    sum2 += e * e;
    ASSERT_EQ(sim.sensors().trunk_pose.translation(), sim.truth().trunk_pose.translation());
  }
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sigma, model.imu().angle_noise, 0.1 * model.imu().angle_noise);
  EXPECT_NEAR(mean, 0.0, 4.0 * model.imu().angle_noise / std::sqrt(n));
}

TEST(HexapodSimulationTest, DroppedOnItsSideIsAFall) {
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, 1);
  const StandingPose pose = stand(sim);
  const Eigen::Vector3d above(centreOf(terrain).x(), centreOf(terrain).y(), 0.15);
  sim.place(poseFromRollPitchYaw(above, 80.0 * kRadiansPerDegree, 0.0, 0.0), pose.joints);
  run(sim, hold(pose), 1.0);
  EXPECT_EQ(sim.status(), SimulationStatus::kFellTilt);
  EXPECT_THROW(sim.step(hold(pose)), std::logic_error);
}

TEST(HexapodSimulationTest, TrunkLandingOnTheGroundIsAFall) {
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, 1);
  // Legs folded up over the trunk: nothing holds it when it drops.
  std::array<LegAngles, kLegCount> folded{};
  for (LegAngles& q : folded)
    q = LegAngles(0.0, 100.0 * kRadiansPerDegree, -30.0 * kRadiansPerDegree);
  const Eigen::Vector3d p(centreOf(terrain).x(), centreOf(terrain).y(), 0.04);
  sim.place(poseFromRollPitchYaw(p, 0.0, 0.0, 0.0), folded);
  RobotCommand command;
  command.joint_targets = folded;
  run(sim, command, 0.5);
  EXPECT_EQ(sim.status(), SimulationStatus::kFellTrunkContact);
  EXPECT_TRUE(isFall(sim.status()));
}

TEST(HexapodSimulationTest, ComingNearTheEdgeEndsTheRunCleanly) {
  const HeightGrid terrain = flat(0.6);
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, 1);
  // Standing with the front feet 1 cm from the +x edge (margin 2 cm).
  const double front = sim.model().stance().feet[kLegLF].x();
  const StandingPose pose = standingPose(
      sim.model(), [&sim](const Eigen::Vector2d& xy) { return sim.surfaceHeight(xy); },
      {0.6 - front - 0.01, 0.3}, 0.0, kTrunkHeight, 0.0005);
  sim.place(pose.trunk_pose, pose.joints);
  sim.step(hold(pose));
  EXPECT_EQ(sim.status(), SimulationStatus::kLeftTerrain);
  EXPECT_FALSE(isFall(sim.status()));
  EXPECT_NEAR(sim.distanceToEdge({0.59, 0.3}), 0.01, 1e-12);
}

TEST(HexapodSimulationTest, ExplodingStateIsASimulationError) {
  const HeightGrid terrain = flat();
  SimulationParams params;
  params.max_linear_speed = 0.05;  // a dropped robot exceeds this at once
  HexapodSimulation sim(HexapodModel(), terrain, params, 1);
  const StandingPose pose = stand(sim);
  Eigen::Isometry3d high = pose.trunk_pose;
  high.translation().z() += 0.05;
  sim.place(high, pose.joints);
  EXPECT_THROW(run(sim, hold(pose), 0.5), SimulationError);
}

TEST(HexapodSimulationTest, RejectsBadPlacementsAndCommands) {
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, 1);
  const StandingPose pose = stand(sim);
  std::array<LegAngles, kLegCount> bad = pose.joints;
  bad[kLegRM][kJointTibia] = 0.0;  // outside [-160°, -30°]
  EXPECT_THROW(sim.place(pose.trunk_pose, bad), InputError);
  RobotCommand command = hold(pose);
  command.joint_targets[kLegRR][kJointCoxa] = std::nan("");
  EXPECT_THROW(sim.step(command), InputError);
  SimulationParams params;
  params.time_step = 0.0;
  EXPECT_THROW(HexapodSimulation(HexapodModel(), terrain, params, 1), InputError);
}

// A scripted run: standing, the left front leg waving. Returns the trunk
// pose and foot centres at the end, which depend on every step.
std::vector<double> scriptedRun(std::uint64_t seed, int steps) {
  const HeightGrid terrain = flat();
  HexapodSimulation sim(HexapodModel(), terrain, SimulationParams{}, seed);
  const StandingPose pose = stand(sim);
  RobotCommand command = hold(pose);
  for (int k = 0; k < steps; ++k) {
    command.joint_targets[kLegLF][kJointFemur] =
        pose.joints[kLegLF][kJointFemur] + 0.3 * std::sin(0.01 * k);
    sim.step(command);
  }
  std::vector<double> state(sim.truth().trunk_pose.data(), sim.truth().trunk_pose.data() + 16);
  for (const Eigen::Vector3d& f : sim.truth().foot_centre)
    state.insert(state.end(), f.data(), f.data() + 3);
  state.push_back(sim.sensors().imu_roll);
  return state;
}

TEST(HexapodSimulationTest, SeededRunsAreBitIdentical) {
  const auto a = scriptedRun(42, 800);
  const auto b = scriptedRun(42, 800);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]) << i;
  const auto c = scriptedRun(43, 800);
  EXPECT_NE(a, c);
}

TEST(HexapodSimulationTest, SeededRunsAreBitIdenticalInParallelThreads) {
  ASSERT_TRUE(odeRandomIsThreadLocal());
  const auto serial = scriptedRun(7, 600);
  std::vector<std::vector<double>> parallel(3);
  std::vector<std::thread> threads;
  for (auto& out : parallel) {
    threads.emplace_back([&out] { out = scriptedRun(7, 600); });
  }
  for (std::thread& t : threads)
    t.join();
  for (const auto& p : parallel)
    EXPECT_EQ(p, serial);
}

TEST(HexapodSimulationTest, InterleavedSimulationsInOneThreadDoNotDisturbEachOther) {
  const HeightGrid terrain = flat();
  HexapodSimulation a(HexapodModel(), terrain, SimulationParams{}, 9);
  HexapodSimulation b(HexapodModel(), terrain, SimulationParams{}, 9);
  const RobotCommand ca = hold(stand(a));
  const RobotCommand cb = hold(stand(b));
  run(a, ca, 0.2);  // a is ahead of b: their solver streams are at different points
  for (int k = 0; k < 300; ++k) {
    a.step(ca);
    b.step(cb);
  }
  run(b, cb, 0.2);
  EXPECT_EQ(a.truth().trunk_pose.matrix(), b.truth().trunk_pose.matrix());
}

}  // namespace
}  // namespace foothold
