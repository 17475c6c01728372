// The walking controller against a kinematic robot (perfect servos, trunk
// where commanded): gait sequencing, path following, the touch-down search
// for ground, the foothold search with trunk-height changes, and the two
// foothold timings.
#include "foothold/control/walking_controller.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "foothold/control/foothold_source.hpp"
#include "foothold/control/kinematic_robot.hpp"
#include "foothold/control/standing_pose.hpp"
#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/trunk_pose.hpp"

namespace foothold {
namespace {

using Ground = GroundHeight;

Ground flatGround() {
  return [](const Eigen::Vector2d&) { return 0.0; };
}

// A source over an analytic ground: the nominal foothold, accepted when
// `accept` says so and the leg reaches it; records every request.
class TestSource final : public FootholdSource {
 public:
  TestSource(const HexapodModel& model, Ground ground)
      : model_(&model), ground_(std::move(ground)) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "test"; }
  ProvidedFoothold choose(const FootholdRequest& request) override {
    requests.push_back(request);
    request_times.push_back(now);
    ProvidedFoothold answer;
    const Eigen::Vector3d p(request.nominal_xy.x(), request.nominal_xy.y(),
                            map_height(request.nominal_xy));
    if (accept && !accept(request)) return answer;
    if (!isFootholdReachableForRequest(*model_, request, p)) return answer;
    answer.found = true;
    answer.position = p + offset;
    answer.q = 0.5;
    return answer;
  }
  [[nodiscard]] double terrainHeight(const Eigen::Vector2d& xy) const override {
    return map_height(xy);
  }

  std::function<bool(const FootholdRequest&)> accept;  // unset: accept all
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();    // added to the answer
  std::vector<FootholdRequest> requests;
  std::vector<double> request_times;
  double now = 0.0;
  // What the source believes the terrain is (may differ from the ground).
  Ground map_height = [](const Eigen::Vector2d&) { return 0.0; };

 private:
  const HexapodModel* model_;
  Ground ground_;
};

struct WalkLog {
  std::unique_ptr<WalkingController> controller;
  std::vector<GaitEvent> events;
  bool finished = false;
  double time = 0.0;
  double max_trunk_z = -1.0;  // highest commanded trunk origin [m]
};

// Runs the controller on a kinematic robot standing at (0.5, 0.5), facing +x.
WalkLog walk(const HexapodModel& model, const GaitParams& gait, const std::vector<BodyStep>& plan,
             TestSource& source, const Ground& ground,
             const std::function<void(const RobotSensors&)>& watch = {},
             const std::function<void(const RobotSensors&, const WalkingController&)>&
                 watch_controller = {}) {
  KinematicRobot robot(model, ground);
  const StandingPose start = standingPose(model, ground, {0.5, 0.5}, 0.0, 0.04, 0.0);
  WalkLog log;
  log.controller = std::make_unique<WalkingController>(model, gait, plan, source);
  WalkingController* controller = log.controller.get();
  controller->start(robot.set(start.trunk_pose, start.joints));
  const double limit = controller->durationBound();
  while (!controller->finished() && robot.sensors().time < limit) {
    source.now = robot.sensors().time;
    const RobotCommand& command = controller->update(robot.sensors());
    for (const GaitEvent& e : controller->events())
      log.events.push_back(e);
    robot.step(*controller, command);
    log.max_trunk_z = std::max(log.max_trunk_z, controller->commandedTrunkPose().translation().z());
    if (watch) watch(robot.sensors());
    if (watch_controller) watch_controller(robot.sensors(), *controller);
  }
  log.finished = controller->finished();
  log.time = robot.sensors().time;
  return log;
}

std::vector<BodyStep> forward(double distance, const GaitParams& gait) {
  return planBodySteps({{PathSegment::Kind::kForward, distance}}, gait);
}

TEST(WalkingControllerTest, WalksThePathOnFlatGround) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  const WalkLog log = walk(model, gait, forward(0.2, gait), source, flatGround());
  const WalkingController* controller = log.controller.get();
  ASSERT_TRUE(log.finished);
  // With a perfect robot the trunk ends exactly where the path says.
  const Eigen::Vector3d end = controller->commandedTrunkPose().translation();
  EXPECT_NEAR(end.x(), 0.7, 1e-9);
  EXPECT_NEAR(end.y(), 0.5, 1e-9);
  EXPECT_NEAR(end.z(), model.trunkOriginHeight(0.04), 1e-3);
  EXPECT_EQ(controller->stepsNotAchievable(), 0);
  EXPECT_EQ(controller->unreachableTargets(), 0);
  // 5 body steps + preparatory + closing half-cycle.
  EXPECT_EQ(controller->halfCyclesDone(), 7);
  EXPECT_EQ(controller->halfCycleCount(), 7);
}

TEST(WalkingControllerTest, TripodsAlternateAndEveryLiftOffIsFollowedByATouchDown) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  const WalkLog log = walk(model, gait, forward(0.2, gait), source, flatGround());
  ASSERT_TRUE(log.finished);
  std::array<int, kLegCount> lift_offs{};
  std::array<bool, kLegCount> airborne{};
  int last_group = -1;
  for (const GaitEvent& e : log.events) {
    const auto l = static_cast<std::size_t>(e.leg);
    if (e.kind == GaitEvent::Kind::kLiftOff) {
      EXPECT_FALSE(airborne[l]);
      airborne[l] = true;
      ++lift_offs[l];
      // No leg of the other tripod may be in the air at the same time.
      const int group = tripodGroupOf(e.leg);
      for (int other : kTripodGroups[static_cast<std::size_t>(1 - group)]) {
        EXPECT_FALSE(airborne[static_cast<std::size_t>(other)])
            << "legs " << e.leg << ", " << other;
      }
      if (last_group >= 0 && group != last_group) {
        // A new half-cycle starts only when the previous tripod is down.
        for (int previous : kTripodGroups[static_cast<std::size_t>(last_group)]) {
          EXPECT_FALSE(airborne[static_cast<std::size_t>(previous)]);
        }
      }
      last_group = group;
    } else {
      EXPECT_TRUE(airborne[l]);
      airborne[l] = false;
      EXPECT_TRUE(e.ground_contact);
      EXPECT_TRUE(e.achievable);
      EXPECT_TRUE(e.foothold.found);
    }
  }
  for (int l = 0; l < kLegCount; ++l) {
    EXPECT_FALSE(airborne[static_cast<std::size_t>(l)]);
    // 7 half-cycles: tripod 1 swings in 4 of them, tripod 0 in 3.
    EXPECT_EQ(lift_offs[static_cast<std::size_t>(l)], tripodGroupOf(l) == 1 ? 4 : 3);
  }
}

TEST(WalkingControllerTest, IntendedStanceMotionIsOneBodyStep) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  const WalkLog log = walk(model, gait, forward(0.2, gait), source, flatGround());
  // Stances that carried the trunk through a full body step (0.04 m) —
  // those between the first and the last lift-off of the walking phase.
  int full = 0;
  for (const GaitEvent& e : log.events) {
    if (e.kind != GaitEvent::Kind::kLiftOff) continue;
    ASSERT_TRUE(std::isfinite(e.intended_motion));
    if (e.intended_motion > 0.02) {
      EXPECT_NEAR(e.intended_motion, gait.step_length, 2e-3);
      ++full;
    }
  }
  EXPECT_GE(full, 12);
}

TEST(WalkingControllerTest, TurnsAndSidestepsByTheCommandedAmounts) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  const std::vector<PathSegment> path = {{PathSegment::Kind::kLateral, 0.06},
                                         {PathSegment::Kind::kTurn, 45.0 * kRadiansPerDegree}};
  const WalkLog log = walk(model, gait, planBodySteps(path, gait), source, flatGround());
  const WalkingController* controller = log.controller.get();
  ASSERT_TRUE(log.finished);
  const Eigen::Isometry3d& pose = controller->commandedTrunkPose();
  EXPECT_NEAR(pose.translation().x(), 0.5, 1e-9);
  EXPECT_NEAR(pose.translation().y(), 0.56, 1e-9);
  EXPECT_NEAR(rollPitchYaw(pose.linear()).yaw, 45.0 * kRadiansPerDegree, 1e-9);
  EXPECT_NEAR(controller->finalCommandedHeading(), 45.0 * kRadiansPerDegree, 1e-12);
}

TEST(WalkingControllerTest, SwingFootSearchesDownForLowerGround) {
  const HexapodModel model;
  const GaitParams gait;
  // The map says flat; the real ground ahead of x = 0.62 is 2 cm lower.
  const Ground ground = [](const Eigen::Vector2d& xy) { return xy.x() > 0.62 ? -0.02 : 0.0; };
  TestSource source(model, ground);
  double lowest = 1.0;
  const WalkLog log =
      walk(model, gait, forward(0.08, gait), source, ground, [&lowest](const RobotSensors& s) {
        for (const Eigen::Vector3d& foot : s.foot_position) {
          if (foot.x() > 0.63) lowest = std::min(lowest, foot.z());
        }
      });
  ASSERT_TRUE(log.finished);
  // The feet went down to the real ground (pressed by press_depth at most).
  EXPECT_NEAR(lowest, -0.02 + model.leg().foot.radius, gait.press_depth + 1e-3);
  int low = 0;
  for (const GaitEvent& e : log.events) {
    if (e.kind != GaitEvent::Kind::kTouchDown) continue;
    EXPECT_TRUE(e.ground_contact);
    if (e.target.x() > 0.625) ++low;
  }
  EXPECT_GE(low, 2);  // the front legs stepped down
}

TEST(WalkingControllerTest, SearchEndsAtTheMaximumReachDepth) {
  const HexapodModel model;
  const GaitParams gait;
  // A pit far deeper than max_reach_depth just ahead of the front feet.
  const Ground ground = [](const Eigen::Vector2d& xy) { return xy.x() > 0.645 ? -0.3 : 0.0; };
  TestSource source(model, ground);
  const WalkLog log = walk(model, gait, forward(0.04, gait), source, ground);
  ASSERT_TRUE(log.finished);
  int no_contact = 0;
  for (const GaitEvent& e : log.events) {
    if (e.kind == GaitEvent::Kind::kTouchDown && !e.ground_contact) ++no_contact;
  }
  EXPECT_GE(no_contact, 1);
}

TEST(WalkingControllerTest, NoAcceptableFootholdIsReportedAndTheNominalOneUsed) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  source.accept = [](const FootholdRequest&) { return false; };
  const WalkLog log = walk(model, gait, forward(0.08, gait), source, flatGround());
  const WalkingController* controller = log.controller.get();
  ASSERT_TRUE(log.finished);
  int touchdowns = 0;
  for (const GaitEvent& e : log.events) {
    if (e.kind != GaitEvent::Kind::kTouchDown) continue;
    ++touchdowns;
    EXPECT_FALSE(e.achievable);
    EXPECT_TRUE(e.ground_contact);
  }
  EXPECT_EQ(controller->stepsNotAchievable(), touchdowns);
  EXPECT_EQ(controller->commandedTrunkHeight(), 0.04);  // nothing helped: unchanged
  // Every candidate trunk height was tried before giving up.
  EXPECT_GT(source.requests.size(), static_cast<std::size_t>(3 * touchdowns));
}

TEST(WalkingControllerTest, ARelaxedFallbackTakesThePlannersChoiceWithoutTheSupportTests) {
  const HexapodModel model;
  std::array<std::vector<Eigen::Vector3d>, 2> targets;
  for (UnachievableFallback fallback :
       {UnachievableFallback::kNominal, UnachievableFallback::kRelaxed}) {
    GaitParams gait;
    gait.unachievable_fallback = fallback;
    TestSource source(model, flatGround());
    // Nothing passes the support tests; without them the source answers
    // 1 cm ahead of the nominal foothold.
    source.accept = [](const FootholdRequest& r) {
      return r.support_radius == 0.0 && r.wall_radius == 0.0 && std::isinf(r.support_drop) &&
             std::isinf(r.lowest_height);
    };
    source.offset = Eigen::Vector3d(0.01, 0.0, 0.0);
    const WalkLog log = walk(model, gait, forward(0.08, gait), source, flatGround());
    ASSERT_TRUE(log.finished);
    const bool relaxed = fallback == UnachievableFallback::kRelaxed;
    int touchdowns = 0;
    for (const GaitEvent& e : log.events) {
      if (e.kind != GaitEvent::Kind::kTouchDown) continue;
      ++touchdowns;
      EXPECT_FALSE(e.achievable);  // still counted as not achievable
      EXPECT_EQ(e.foothold.found, relaxed);
      // The foot goes where the fallback says.
      EXPECT_NEAR(e.target.x(), e.foothold.position.x(), 1e-9);
      EXPECT_NEAR(e.target.y(), e.foothold.position.y(), 1e-9);
      targets[relaxed ? 1 : 0].push_back(e.target);
    }
    EXPECT_GT(touchdowns, 0);
    EXPECT_EQ(log.controller->stepsNotAchievable(), touchdowns);
  }
  // The same steps, each foot 1 cm ahead of the nominal foothold.
  ASSERT_EQ(targets[0].size(), targets[1].size());
  for (std::size_t k = 0; k < targets[0].size(); ++k) {
    EXPECT_NEAR(targets[1][k].x() - targets[0][k].x(), 0.01, 1e-9) << k;
    EXPECT_NEAR(targets[1][k].y(), targets[0][k].y(), 1e-9) << k;
  }
}

TEST(WalkingControllerTest, RaisesTheTrunkWhenOnlyAHigherTrunkFindsFootholds) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  // Footholds are acceptable only with the trunk at 6 cm clearance or more.
  const double needed = model.trunkOriginHeight(0.06) - 1e-9;
  source.accept = [needed](const FootholdRequest& r) {
    return r.trunk_at_touchdown.translation().z() >= needed;
  };
  const WalkLog log = walk(model, gait, forward(0.08, gait), source, flatGround());
  const WalkingController* controller = log.controller.get();
  ASSERT_TRUE(log.finished);
  EXPECT_EQ(controller->stepsNotAchievable(), 0);
  EXPECT_NEAR(controller->commandedTrunkHeight(), 0.06, 1e-12);
  EXPECT_NEAR(controller->commandedTrunkPose().translation().z(), model.trunkOriginHeight(0.06),
              2e-3);
}

TEST(WalkingControllerTest, MovesTheFootToTheChosenFootholdAfterTheSwing) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  source.offset = Eigen::Vector3d(0.02, -0.015, 0.0);  // the "best" cell is off-nominal
  const WalkLog log = walk(model, gait, forward(0.08, gait), source, flatGround());
  ASSERT_TRUE(log.finished);
  std::size_t request = 0;
  for (const GaitEvent& e : log.events) {
    if (e.kind != GaitEvent::Kind::kTouchDown) continue;
    // The foot went to the source's point, not to the nominal one.
    EXPECT_NEAR(e.target.x(), e.foothold.position.x(), 1e-9);
    EXPECT_NEAR(e.target.y(), e.foothold.position.y(), 1e-9);
    ++request;
  }
  EXPECT_GT(request, 0u);
}

TEST(WalkingControllerTest, EndOfSwingTimingSearchesAfterTheTransfer) {
  const HexapodModel model;
  GaitParams gait;
  gait.select_at = FootholdTiming::kEndOfSwing;
  TestSource source(model, flatGround());
  const WalkLog log = walk(model, gait, forward(0.04, gait), source, flatGround());
  ASSERT_TRUE(log.finished);
  // The first search happens at the end of the first transfer.
  ASSERT_FALSE(source.request_times.empty());
  EXPECT_NEAR(source.request_times.front(), gait.stand_time + 0.5 * gait.cycle_time, 0.005);
}

TEST(WalkingControllerTest, BeforeSwingTimingSearchesFirstAndClearsTheMappedTerrain) {
  const HexapodModel model;
  GaitParams gait;
  gait.select_at = FootholdTiming::kBeforeSwing;
  // A 1.5 cm ridge across the path of the feet, known to the map but not
  // to the ground (so the feet are never stopped by it).
  TestSource source(model, flatGround());
  source.map_height = [](const Eigen::Vector2d& xy) {
    return std::abs(xy.x() - 0.655) < 0.005 ? 0.015 : 0.0;
  };
  double max_z = -1.0;
  const WalkLog log =
      walk(model, gait, forward(0.04, gait), source, flatGround(), [&max_z](const RobotSensors& s) {
        for (const Eigen::Vector3d& foot : s.foot_position) {
          if (std::abs(foot.x() - 0.655) < 0.005) max_z = std::max(max_z, foot.z());
        }
      });
  ASSERT_TRUE(log.finished);
  ASSERT_FALSE(source.request_times.empty());
  EXPECT_NEAR(source.request_times.front(), gait.stand_time, 0.005);
  // Feet crossing the ridge pass above it with the foot sphere.
  EXPECT_GT(max_z, 0.015 + model.leg().foot.radius);
}

// Stepping stones 4 cm square, 2.5 cm gaps 5 cm deep, the grid aligned so
// that nominal footholds fall both on stones and in gaps.
double steppingStones(const Eigen::Vector2d& xy) {
  constexpr double kPitch = 0.065;
  constexpr double kStone = 0.04;
  const double u = std::fmod(xy.x() + 10.0 * kPitch, kPitch);
  const double v = std::fmod(xy.y() + 10.0 * kPitch, kPitch);
  return u < kStone && v < kStone ? 0.0 : -0.05;
}

// Height of the end of every nominal swing above the highest mapped
// terrain within `radius` of it, less the foot radius: the smallest over a
// walk over stepping stones.
double lowestSwingEndClearance(const GaitParams& gait, double radius) {
  const HexapodModel model;
  TestSource source(model, steppingStones);
  source.map_height = steppingStones;
  std::array<LegPhase, kLegCount> phase{};
  phase.fill(LegPhase::kStance);
  double lowest = std::numeric_limits<double>::infinity();
  int swing_ends = 0;
  const WalkLog log =
      walk(model, gait, forward(0.16, gait), source, steppingStones, {},
           [&](const RobotSensors& s, const WalkingController& c) {
             for (int l = 0; l < kLegCount; ++l) {
               const auto ls = static_cast<std::size_t>(l);
               const LegPhase now = c.legPhase(l);
               if (phase[ls] == LegPhase::kSwing && now != LegPhase::kSwing) {
                 const Eigen::Vector3d& foot = s.foot_position[ls];
                 double highest = -std::numeric_limits<double>::infinity();
                 for (double dx = -radius; dx <= radius + 1e-9; dx += 0.001) {
                   for (double dy = -radius; dy <= radius + 1e-9; dy += 0.001) {
                     if (dx * dx + dy * dy <= radius * radius)
                       highest = std::max(highest,
                                          steppingStones(foot.head<2>() + Eigen::Vector2d(dx, dy)));
                   }
                 }
                 lowest = std::min(lowest, foot.z() - model.leg().foot.radius - highest);
                 ++swing_ends;
               }
               phase[ls] = now;
             }
           });
  EXPECT_TRUE(log.finished);
  EXPECT_GE(swing_ends, 18);
  return lowest;
}

TEST(WalkingControllerTest, EndOfSwingEndsAboveTheMappedTerrainAroundItsEnd) {
  GaitParams gait;
  gait.select_at = FootholdTiming::kEndOfSwing;
  ASSERT_TRUE(gait.swing_over_mapped_terrain);
  const double radius = 0.008 + gait.swing_end_radius;
  // The swing ends above every stone within the radius, by the swing
  // margin (less the 5 mm of the sampled map and the approach's slant).
  EXPECT_GT(lowestSwingEndClearance(gait, radius), 0.0);
  // The paper's end height: some nominal footholds are in gaps, and the
  // swing ends in them, below the stones beside it.
  gait.swing_end_radius = 0.0;
  EXPECT_LT(lowestSwingEndClearance(gait, radius), -0.02);
}

// The highest foot of any swing, and the foot positions of every step.
struct SwingTrace {
  double highest_swing_foot = -1.0;  // [m]
  int struck_steps = 0;  // control steps a swing foot touched the ground after leaving it
  std::vector<Eigen::Vector3d> feet;
};

SwingTrace traceSwings(const GaitParams& gait, const Ground& ground) {
  const HexapodModel model;
  TestSource source(model, ground);  // believes the ground is flat
  SwingTrace trace;
  std::array<bool, kLegCount> airborne{};
  const WalkLog log =
      walk(model, gait, forward(0.12, gait), source, ground, {},
           [&](const RobotSensors& s, const WalkingController& c) {
             for (int l = 0; l < kLegCount; ++l) {
               const Eigen::Vector3d& foot = s.foot_position[static_cast<std::size_t>(l)];
               trace.feet.push_back(foot);
               const auto ls = static_cast<std::size_t>(l);
               if (c.legPhase(l) != LegPhase::kSwing) {
                 airborne[ls] = false;
                 continue;
               }
               trace.highest_swing_foot = std::max(trace.highest_swing_foot, foot.z());
               if (!s.foot_contact[ls]) airborne[ls] = true;
               if (s.foot_contact[ls] && airborne[ls]) ++trace.struck_steps;
             }
           });
  EXPECT_TRUE(log.finished);
  return trace;
}

// A swing foot that strikes terrain the map does not show is lifted, by at
// most swing_reflex_lift; a walk without a strike is unchanged by the reflex.
TEST(WalkingControllerTest, TheStumbleReflexLiftsAStrikingSwingFoot) {
  GaitParams off;
  GaitParams on;
  on.swing_reflex_lift = 0.03;
  const SwingTrace flat_off = traceSwings(off, flatGround());
  const SwingTrace flat_on = traceSwings(on, flatGround());
  ASSERT_EQ(flat_on.feet.size(), flat_off.feet.size());
  for (std::size_t i = 0; i < flat_on.feet.size(); ++i)
    ASSERT_EQ(flat_on.feet[i], flat_off.feet[i]) << i;

  // An unmapped 3.5 cm kerb across the path just ahead of the front feet:
  // the mapped swing passes through it (the kinematic robot's feet go
  // where they are sent), and the reflex lifts the feet that touch it.
  const Ground kerb = [](const Eigen::Vector2d& xy) {
    return std::abs(xy.x() - 0.66) < 0.01 ? 0.035 : 0.0;
  };
  const SwingTrace kerb_off = traceSwings(off, kerb);
  const SwingTrace kerb_on = traceSwings(on, kerb);
  EXPECT_EQ(flat_off.struck_steps, 0);
  EXPECT_GT(kerb_off.struck_steps, 10);
  // (Some nominal footholds lie on the kerb: their swings end in it.)
  EXPECT_LT(kerb_on.struck_steps, 3 * kerb_off.struck_steps / 4);
  EXPECT_LE(kerb_on.highest_swing_foot, kerb_off.highest_swing_foot + on.swing_reflex_lift + 1e-9);
}

TEST(WalkingControllerTest, OptionallyKeepsTheTrunkClearOfTheTerrainUnderIt) {
  const HexapodModel model;
  GaitParams gait;
  gait.trunk_terrain_clearance = 0.01;
  // A 6 cm block under the trunk's path, between the feet; the feet never touch it.
  TestSource source(model, flatGround());
  source.map_height = [](const Eigen::Vector2d& xy) {
    return std::abs(xy.x() - 0.56) < 0.02 && std::abs(xy.y() - 0.5) < 0.02 ? 0.06 : 0.0;
  };
  const WalkLog log = walk(model, gait, forward(0.12, gait), source, flatGround());
  ASSERT_TRUE(log.finished);
  // The trunk rose over the block: underside ≥ block + clearance while over it.
  const double needed = 0.06 + 0.01 + 0.5 * model.trunk().size.z();
  EXPECT_GE(log.max_trunk_z, needed - 1e-9);
  gait.trunk_terrain_clearance = 0.0;
  const WalkLog plain = walk(model, gait, forward(0.12, gait), source, flatGround());
  EXPECT_LT(plain.max_trunk_z, model.trunkOriginHeight(0.04) + 1e-3);
}

TEST(WalkingControllerTest, StandsStillForAnEmptyPlan) {
  const HexapodModel model;
  const GaitParams gait;
  TestSource source(model, flatGround());
  const WalkLog log = walk(model, gait, {}, source, flatGround());
  EXPECT_TRUE(log.finished);
  EXPECT_TRUE(log.events.empty());
  EXPECT_NEAR(log.time, 2.0 * gait.stand_time, 0.01);
}

TEST(WalkingControllerTest, RejectsBadUse) {
  const HexapodModel model;
  GaitParams gait;
  TestSource source(model, flatGround());
  WalkingController controller(model, gait, {}, source);
  EXPECT_THROW((void)controller.update(RobotSensors{}), std::logic_error);
  gait.trunk_height = 0.2;  // above the robot's maximum
  EXPECT_THROW(WalkingController(model, gait, {}, source), InputError);
  EXPECT_THROW(WalkingController(model, GaitParams{}, {{std::nan(""), 0.0, 0.0}}, source),
               InputError);
}

}  // namespace
}  // namespace foothold
