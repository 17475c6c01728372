// Friction is isotropic Coulomb friction: a box slides exactly as far as
// Coulomb's law says, in every direction, on flat ground and on slopes, and
// holds where the law says it holds. (The test rig uses the feet's contact
// code; NOTES-ODE.md records ODE's default friction pyramid, which held a
// box pushed diagonally at up to √2·μ.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "foothold/core/error.hpp"
#include "foothold/sim/sliding_block.hpp"

namespace foothold {
namespace {

constexpr double kG = 9.81;
constexpr double kMu = 0.5;
constexpr double kDuration = 0.4;
constexpr double kDeg = std::numbers::pi / 180.0;
// Sliding distances must match the closed form to 3 %, directions to 5°;
// a box that should hold may creep at most 0.1 mm.
constexpr double kDistanceTolerance = 0.03;
constexpr double kDirectionTolerance = 5.0 * kDeg;
constexpr double kHoldTolerance = 1e-4;

// A plane through the origin descending along `downhill_deg` with slope `slope_deg`.
HeightGrid plane(double slope_deg, double downhill_deg) {
  GridGeometry g;
  g.rows = 61;
  g.cols = 61;
  g.resolution = 0.01;
  g.origin = Eigen::Vector2d(-0.3, -0.3);
  HeightGrid grid(g);
  const double t = std::tan(slope_deg * kDeg);
  const Eigen::Vector2d d(std::cos(downhill_deg * kDeg), std::sin(downhill_deg * kDeg));
  for (int i = 0; i < g.rows; ++i) {
    for (int j = 0; j < g.cols; ++j)
      grid(i, j) = -t * cellCentre(g, {i, j}).dot(d);
  }
  return grid;
}

double angleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

class SlopeDirections : public ::testing::TestWithParam<double> {};

TEST_P(SlopeDirections, BoxSlidesDownASteepSlopeAsCoulombSays) {
  const double downhill = GetParam();
  const double slope = 30.0;  // steeper than atan(0.5) = 26.6°
  SlidingBlockSetup setup;
  setup.friction = kMu;
  setup.duration = kDuration;
  const SlidingBlockResult r = simulateSlidingBlock(plane(slope, downhill), setup);
  const double a = kG * (std::sin(slope * kDeg) - kMu * std::cos(slope * kDeg));
  const double expected = 0.5 * a * kDuration * kDuration;
  EXPECT_NEAR(r.displacement.norm(), expected, kDistanceTolerance * expected);
  const Eigen::Vector2d d(std::cos(downhill * kDeg), std::sin(downhill * kDeg));
  EXPECT_LT(angleBetween(r.displacement.head<2>(), d), kDirectionTolerance);
}

TEST_P(SlopeDirections, BoxHoldsOnASlopeShallowerThanTheFrictionAngle) {
  SlidingBlockSetup setup;
  setup.friction = kMu;
  setup.duration = kDuration;
  const SlidingBlockResult r = simulateSlidingBlock(plane(20.0, GetParam()), setup);
  EXPECT_LT(r.displacement.norm(), kHoldTolerance);
}

INSTANTIATE_TEST_SUITE_P(Directions, SlopeDirections,
                         ::testing::Values(0.0, 30.0, 45.0, 60.0, 90.0, 135.0, 200.0));

class PushDirections : public ::testing::TestWithParam<double> {};

TEST_P(PushDirections, PushedBoxSlidesOnFlatGroundAsCoulombSays) {
  const double direction = GetParam();
  SlidingBlockSetup setup;
  setup.friction = kMu;
  setup.duration = kDuration;
  const double force = 4.0;  // > μ·m·g = 2.45 N
  const Eigen::Vector2d d(std::cos(direction * kDeg), std::sin(direction * kDeg));
  setup.push = Eigen::Vector3d(force * d.x(), force * d.y(), 0.0);
  const SlidingBlockResult r = simulateSlidingBlock(plane(0.0, 0.0), setup);
  const double expected = 0.5 * (force / setup.mass - kMu * kG) * kDuration * kDuration;
  EXPECT_NEAR(r.displacement.norm(), expected, kDistanceTolerance * expected);
  EXPECT_LT(angleBetween(r.displacement.head<2>(), d), kDirectionTolerance);
  EXPECT_NEAR(r.displacement.z(), 0.0, 1e-3);
}

TEST_P(PushDirections, BoxPushedBelowTheFrictionLimitStaysOnFlatGround) {
  const double direction = GetParam();
  SlidingBlockSetup setup;
  setup.friction = kMu;
  setup.duration = kDuration;
  const double force = 0.9 * kMu * setup.mass * kG;
  setup.push =
      Eigen::Vector3d(force * std::cos(direction * kDeg), force * std::sin(direction * kDeg), 0.0);
  const SlidingBlockResult r = simulateSlidingBlock(plane(0.0, 0.0), setup);
  EXPECT_LT(r.displacement.head<2>().norm(), kHoldTolerance);
}

INSTANTIATE_TEST_SUITE_P(Directions, PushDirections,
                         ::testing::Values(0.0, 30.0, 45.0, 60.0, 90.0, 135.0, 225.0));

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
}

}  // namespace
}  // namespace foothold
