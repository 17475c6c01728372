// Friction is isotropic Coulomb friction: a body slides exactly as far as
// Coulomb's law says, in every direction, on flat ground and on slopes, and
// holds where the law says it holds. The rig uses the feet's contact code on a
// foot (a sphere that cannot roll, the robot's case) with each engine profile,
// and on a box (four corner contacts at once) with QuickStep. (ODE's default
// friction pyramid holds a box pushed diagonally at up to √2·μ;
// docs/simulator.md "Contacts and friction" has the fix and why the box is not
// run with the direct solver.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/sim/simulation_yaml.hpp"
#include "foothold/sim/sliding_block.hpp"

namespace foothold {
namespace {

constexpr double kG = 9.81;
constexpr double kMu = 0.5;
constexpr double kDuration = 0.4;
// Sliding distances must match the closed form to 3 %, directions to 5°;
// a body that should hold may creep at most 0.1 mm.
constexpr double kDistanceTolerance = 0.03;
constexpr double kDirectionTolerance = 5.0 * kRadiansPerDegree;
constexpr double kHoldTolerance = 1e-4;

// A plane through the origin descending along `downhill_deg` with slope `slope_deg`.
HeightGrid plane(double slope_deg, double downhill_deg) {
  GridGeometry g;
  g.rows = 61;
  g.cols = 61;
  g.resolution = 0.01;
  g.origin = Eigen::Vector2d(-0.3, -0.3);
  HeightGrid grid(g);
  const double t = std::tan(slope_deg * kRadiansPerDegree);
  const Eigen::Vector2d d(std::cos(downhill_deg * kRadiansPerDegree),
                          std::sin(downhill_deg * kRadiansPerDegree));
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j)
      grid(i, j) = -t * cellCentre(g, {i, j}).dot(d);
  }
  return grid;
}

double angleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

// The engine profiles: the default (configs/simulation.yaml) and QuickStep
// (configs/simulation-quickstep.yaml).
enum class Engine { kDefault, kQuickStep };

SimulationParams engine(Engine e) {
  if (e == Engine::kDefault) return SimulationParams{};
  return loadSimulationParams(std::string(FOOTHOLD_SOURCE_DIR) +
                              "/configs/simulation-quickstep.yaml");
}

// (engine profile, body, direction [deg])
using FrictionCase = std::tuple<Engine, SlidingBody, double>;

std::string caseName(const ::testing::TestParamInfo<FrictionCase>& info) {
  const auto& [e, body, direction] = info.param;
  return std::string(e == Engine::kDefault ? "Default" : "QuickStep") +
         (body == SlidingBody::kFoot ? "Foot" : "Box") + "_" +
         std::to_string(static_cast<int>(direction)) + "deg";
}

SlidingBlockSetup rig(const FrictionCase& c) {
  SlidingBlockSetup setup;
  setup.engine = engine(std::get<0>(c));
  setup.body = std::get<1>(c);
  setup.friction = kMu;
  setup.duration = kDuration;
  return setup;
}

// The foot with both profiles, the box with QuickStep.
auto cases(std::initializer_list<double> directions) {
  std::vector<FrictionCase> all;
  for (double d : directions) {
    all.emplace_back(Engine::kDefault, SlidingBody::kFoot, d);
    all.emplace_back(Engine::kQuickStep, SlidingBody::kFoot, d);
    all.emplace_back(Engine::kQuickStep, SlidingBody::kBox, d);
  }
  return ::testing::ValuesIn(all);
}

class SlopeDirections : public ::testing::TestWithParam<FrictionCase> {};

TEST_P(SlopeDirections, SlidesDownASteepSlopeAsCoulombSays) {
  const double downhill = std::get<2>(GetParam());
  const double slope = 30.0;  // steeper than atan(0.5) = 26.6°
  const SlidingBlockResult r = simulateSlidingBlock(plane(slope, downhill), rig(GetParam()));
  const double a =
      kG * (std::sin(slope * kRadiansPerDegree) - kMu * std::cos(slope * kRadiansPerDegree));
  const double expected = 0.5 * a * kDuration * kDuration;
  EXPECT_NEAR(r.displacement.norm(), expected, kDistanceTolerance * expected);
  const Eigen::Vector2d d(std::cos(downhill * kRadiansPerDegree),
                          std::sin(downhill * kRadiansPerDegree));
  EXPECT_LT(angleBetween(r.displacement.head<2>(), d), kDirectionTolerance);
}

TEST_P(SlopeDirections, HoldsOnASlopeShallowerThanTheFrictionAngle) {
  const SlidingBlockResult r =
      simulateSlidingBlock(plane(20.0, std::get<2>(GetParam())), rig(GetParam()));
  EXPECT_LT(r.displacement.norm(), kHoldTolerance);
}

INSTANTIATE_TEST_SUITE_P(Directions, SlopeDirections,
                         cases({0.0, 30.0, 45.0, 60.0, 90.0, 135.0, 200.0}), caseName);

class PushDirections : public ::testing::TestWithParam<FrictionCase> {};

// The body starts at rest in contact, so the first step already has
// friction: ODE's default pyramid then lets it start along one of its edges,
// and only friction without a sideways part while sliding turns it onto the
// push (a box once slid 29° off a push at 30°).
TEST_P(PushDirections, PushedBodySlidesOnFlatGroundAsCoulombSays) {
  const double direction = std::get<2>(GetParam());
  SlidingBlockSetup setup = rig(GetParam());
  const double force = 4.0;  // > μ·m·g = 2.45 N
  const Eigen::Vector2d d(std::cos(direction * kRadiansPerDegree),
                          std::sin(direction * kRadiansPerDegree));
  setup.push = Eigen::Vector3d(force * d.x(), force * d.y(), 0.0);
  const SlidingBlockResult r = simulateSlidingBlock(plane(0.0, 0.0), setup);
  const double expected = 0.5 * (force / setup.mass - kMu * kG) * kDuration * kDuration;
  EXPECT_NEAR(r.displacement.norm(), expected, kDistanceTolerance * expected);
  EXPECT_LT(angleBetween(r.displacement.head<2>(), d), kDirectionTolerance);
  EXPECT_NEAR(r.displacement.z(), 0.0, 1e-3);
}

TEST_P(PushDirections, PushedBelowTheFrictionLimitStaysOnFlatGround) {
  const double direction = std::get<2>(GetParam());
  SlidingBlockSetup setup = rig(GetParam());
  const double force = 0.9 * kMu * setup.mass * kG;
  setup.push = Eigen::Vector3d(force * std::cos(direction * kRadiansPerDegree),
                               force * std::sin(direction * kRadiansPerDegree), 0.0);
  const SlidingBlockResult r = simulateSlidingBlock(plane(0.0, 0.0), setup);
  EXPECT_LT(r.displacement.head<2>().norm(), kHoldTolerance);
}

INSTANTIATE_TEST_SUITE_P(Directions, PushDirections,
                         cases({0.0, 30.0, 45.0, 60.0, 90.0, 135.0, 225.0}), caseName);

TEST(SlidingBlockTest, RejectsBadSetups) {
  SlidingBlockSetup setup;
  setup.mass = 0.0;
  EXPECT_THROW((void)simulateSlidingBlock(plane(0, 0), setup), InputError);
  setup = SlidingBlockSetup{};
  setup.start_xy = Eigen::Vector2d(5.0, 5.0);
  EXPECT_THROW((void)simulateSlidingBlock(plane(0, 0), setup), InputError);
  setup = SlidingBlockSetup{};
  setup.max_contacts = 0;
  EXPECT_THROW((void)simulateSlidingBlock(plane(0, 0), setup), InputError);
  setup = SlidingBlockSetup{};
  setup.body = SlidingBody::kFoot;
  setup.foot_radius = 0.0;
  EXPECT_THROW((void)simulateSlidingBlock(plane(0, 0), setup), InputError);
}

}  // namespace
}  // namespace foothold
