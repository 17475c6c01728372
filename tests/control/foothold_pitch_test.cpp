#include "foothold/control/foothold_pitch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace foothold {
namespace {

// Footholds at random places on the plane z = slope·u + across·v + 0.1, with
// u along the heading `yaw` and v to its left; the v positions come in pairs
// ±v at the same u (a hexapod's left and right feet), so that v does not
// correlate with u and the least-squares line along u has slope `slope`.
std::array<Eigen::Vector3d, kLegCount> onPlane(double slope, double across, double yaw,
                                               std::mt19937& rng) {
  std::uniform_real_distribution<double> u_of(-0.2, 0.2), v_of(0.05, 0.15);
  const Eigen::Vector2d forward(std::cos(yaw), std::sin(yaw)), left(-forward.y(), forward.x());
  const Eigen::Vector2d origin(0.3, -0.4);
  std::array<Eigen::Vector3d, kLegCount> footholds;
  for (int pair = 0; pair < 3; ++pair) {
    const double u = u_of(rng), v = v_of(rng);
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector2d xy = origin + u * forward + side * v * left;
      footholds[static_cast<std::size_t>(2 * pair + (side > 0 ? 0 : 1))] =
          Eigen::Vector3d(xy.x(), xy.y(), slope * u + across * side * v + 0.1);
    }
  }
  return footholds;
}

TEST(FootholdPitchTest, IsMinusTheArctangentOfTheSlopeAlongTheHeading) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> slope_of(-0.5, 0.5), yaw_of(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double slope = slope_of(rng), across = slope_of(rng), yaw = yaw_of(rng);
    const auto footholds = onPlane(slope, across, yaw, rng);
    EXPECT_NEAR(footholdPitch(footholds, yaw), -std::atan(slope), 1e-12)
        << "slope " << slope << ", across " << across << ", yaw " << yaw;
  }
}

TEST(FootholdPitchTest, ClimbingLowersTheTail) {
  std::mt19937 rng(6);
  // Rising along the heading: a negative pitch, the nose up.
  EXPECT_LT(footholdPitch(onPlane(0.2, 0.0, 0.0, rng), 0.0), 0.0);
  // The same footholds walked the other way: descending, the nose down.
  const auto footholds = onPlane(0.2, 0.0, 0.0, rng);
  EXPECT_NEAR(footholdPitch(footholds, std::numbers::pi), -footholdPitch(footholds, 0.0), 1e-12);
}

TEST(FootholdPitchTest, IsZeroWithoutSpreadAlongTheHeadingOrWithAnUnknownFoothold) {
  std::array<Eigen::Vector3d, kLegCount> in_a_row;
  for (int l = 0; l < kLegCount; ++l)
    in_a_row[static_cast<std::size_t>(l)] = Eigen::Vector3d(0.5, 0.1 * l, 0.02 * l);
  EXPECT_EQ(footholdPitch(in_a_row, 0.0), 0.0);  // all at one distance along +x
  std::mt19937 rng(7);
  auto footholds = onPlane(0.3, 0.0, 0.0, rng);
  footholds[2].z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(footholdPitch(footholds, 0.0), 0.0);
}

TEST(FootholdPitchTest, GroundPitchIsTheCentralDifferenceAlongTheHeading) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> slope_of(-1.0, 1.0), height_of(-0.5, 0.5);
  for (int trial = 0; trial < 100; ++trial) {
    const double slope = slope_of(rng), z = height_of(rng);
    EXPECT_NEAR(groundPitch(z - slope * kGroundPitchHalfSpan, z + slope * kGroundPitchHalfSpan),
                -std::atan(slope), 1e-12);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(groundPitch(nan, 0.0)));
  EXPECT_TRUE(std::isnan(groundPitch(0.0, nan)));
}

TEST(FootholdPitchTest, StepPitchIsZeroOnAPlaneAndTheFootholdsPitchOnLevelTreads) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> slope_of(-0.5, 0.5), yaw_of(-3.0, 3.0);
  for (int trial = 0; trial < 100; ++trial) {
    // A plane: the ground under every foot has the footholds' own pitch.
    const double slope = slope_of(rng), yaw = yaw_of(rng);
    const auto footholds = onPlane(slope, slope_of(rng), yaw, rng);
    std::array<double, kLegCount> ground;
    ground.fill(-std::atan(slope));
    EXPECT_NEAR(stepPitch(footholds, ground, yaw), 0.0, 1e-12);
    // Level treads (ground pitch 0): all of the footholds' pitch is the steps'.
    ground.fill(0.0);
    EXPECT_NEAR(stepPitch(footholds, ground, yaw), footholdPitch(footholds, yaw), 1e-15);
  }
}

TEST(FootholdPitchTest, StepPitchLeavesUnknownGroundOut) {
  std::mt19937 rng(10);
  const auto footholds = onPlane(0.3, 0.0, 0.0, rng);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::array<double, kLegCount> ground;
  ground.fill(nan);
  EXPECT_DOUBLE_EQ(stepPitch(footholds, ground, 0.0), footholdPitch(footholds, 0.0));
  ground[0] = -0.1;  // one known leg: its pitch is the mean
  ground[3] = nan;
  EXPECT_NEAR(stepPitch(footholds, ground, 0.0), footholdPitch(footholds, 0.0) + 0.1, 1e-15);
  ground[4] = -0.3;  // two: their mean
  EXPECT_NEAR(stepPitch(footholds, ground, 0.0), footholdPitch(footholds, 0.0) + 0.2, 1e-15);
}

TEST(FootholdPitchTest, StepPitchTakesTheMedianOfTheGround) {
  // Level treads under five feet and a riser within the span of the sixth:
  // that one foot does not cancel the flight's pitch.
  std::mt19937 rng(11);
  const auto footholds = onPlane(0.3, 0.0, 0.0, rng);
  std::array<double, kLegCount> ground{};
  ground[2] = -std::atan(1.5);  // a 3 cm riser within the 2 cm span
  EXPECT_DOUBLE_EQ(stepPitch(footholds, ground, 0.0), footholdPitch(footholds, 0.0));
  // An odd count of known legs: the middle one; an even count: the mean of the middle two.
  ground = {0.05, -0.2, 0.01, std::numeric_limits<double>::quiet_NaN(), 0.3, -0.4};
  EXPECT_NEAR(stepPitch(footholds, ground, 0.0), footholdPitch(footholds, 0.0) - 0.01, 1e-15);
  ground[3] = 0.02;
  EXPECT_NEAR(stepPitch(footholds, ground, 0.0), footholdPitch(footholds, 0.0) - 0.015, 1e-15);
}

TEST(FootholdPitchTest, SoftDeadBandIsZeroInsideAndShiftedOutside) {
  EXPECT_EQ(softDeadBand(0.05, 0.07), 0.0);
  EXPECT_EQ(softDeadBand(-0.07, 0.07), 0.0);
  EXPECT_NEAR(softDeadBand(0.2, 0.07), 0.13, 1e-15);
  EXPECT_NEAR(softDeadBand(-0.2, 0.07), -0.13, 1e-15);
  EXPECT_EQ(softDeadBand(-0.2, 0.0), -0.2);  // no band: the pitch itself
  // Continuous at the band's edges.
  EXPECT_NEAR(softDeadBand(0.07 + 1e-9, 0.07), 1e-9, 1e-15);
}

}  // namespace
}  // namespace foothold
