#include "foothold/robot/hexapod_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "foothold/robot/leg_kinematics.hpp"

namespace foothold {
namespace {

constexpr double kTolerance = 1e-12;

// Belter et al. 2010, §III: Ragno weighs 2.155 kg and fits in a 33 × 30 cm box.
constexpr double kRagnoMass = 2.155;
constexpr double kBoxLong = 0.33;
constexpr double kBoxShort = 0.30;

TEST(HexapodModel, DefaultIsRagnoWithItsPublishedMass) {
  const HexapodModel model;
  EXPECT_EQ(model.name(), "ragno");
  EXPECT_NEAR(model.totalMass(), kRagnoMass, kTolerance);
  EXPECT_NEAR(model.totalMass(), model.trunk().mass + 6.0 * model.leg().mass(), kTolerance);
}

/// Horizontal bounding box of the trunk, every joint and every foot sphere.
Eigen::AlignedBox2d stanceFootprint(const HexapodModel& model, double trunk_height) {
  Eigen::AlignedBox2d box;
  const Eigen::Vector3d half = 0.5 * model.trunk().size;
  box.extend(Eigen::Vector2d(half.x(), half.y()));
  box.extend(Eigen::Vector2d(-half.x(), -half.y()));
  const double radius = model.leg().foot.radius;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const IKResult ik = solveLegIK(model, leg, model.nominalFootInTrunk(leg, trunk_height));
    EXPECT_TRUE(ik.ok) << legName(leg) << " at " << trunk_height;
    const LegPose pose = legPose(model, leg, ik.angles);
    for (const Eigen::Vector3d& point : {pose.coxa_joint, pose.femur_joint, pose.tibia_joint}) {
      box.extend(point.head<2>());
    }
    box.extend(pose.foot.head<2>() + Eigen::Vector2d::Constant(radius));
    box.extend(pose.foot.head<2>() - Eigen::Vector2d::Constant(radius));
  }
  return box;
}

TEST(HexapodModel, RagnoStandingFitsInA33By30Box) {
  const HexapodModel model;
  const StanceParams& stance = model.stance();
  for (double height : {stance.min_trunk_height, stance.trunk_height, stance.max_trunk_height}) {
    const Eigen::Vector2d extent = stanceFootprint(model, height).sizes();
    EXPECT_LE(extent.maxCoeff(), kBoxLong) << "at trunk height " << height;
    EXPECT_LE(extent.minCoeff(), kBoxShort) << "at trunk height " << height;
    // Not a degenerate pass: the legs do spread well beyond the trunk.
    EXPECT_GT(extent.minCoeff(), 2.0 * model.trunk().size.y());
  }
}

TEST(HexapodModel, NominalFeetRestOnFlatGroundAtTheTrunkHeight) {
  const HexapodModel model;
  for (double height : {0.015, 0.04, 0.07}) {
    const double origin_height = model.trunkOriginHeight(height);
    EXPECT_NEAR(origin_height - 0.5 * model.trunk().size.z(), height, kTolerance);
    for (int leg = 0; leg < kLegCount; ++leg) {
      const Eigen::Vector3d foot = model.nominalFootInTrunk(leg, height);
      // The bottom of the foot sphere is at ground level (z = 0 in the world).
      EXPECT_NEAR(origin_height + foot.z() - model.leg().foot.radius, 0.0, kTolerance);
      EXPECT_NEAR(foot.x(), model.stance().feet[static_cast<std::size_t>(leg)].x(), kTolerance);
    }
  }
  EXPECT_TRUE(model.nominalFootInTrunk(kLegLM).isApprox(
      model.nominalFootInTrunk(kLegLM, model.stance().trunk_height)));
}

TEST(HexapodModel, MountYawIsNormalised) {
  HexapodParams params;
  params.mounts[kLegLF].yaw = 405.0 * kRadiansPerDegree;
  params.mounts[kLegRF].yaw = -405.0 * kRadiansPerDegree;
  const HexapodModel model(params);
  EXPECT_NEAR(model.mount(kLegLF).yaw, 45.0 * kRadiansPerDegree, kTolerance);
  EXPECT_NEAR(model.mount(kLegRF).yaw, -45.0 * kRadiansPerDegree, kTolerance);
  EXPECT_THROW((void)model.mount(6), InputError);
  EXPECT_THROW((void)model.nominalFootInTrunk(-1), InputError);
}

struct BadParamsCase {
  std::string expected_key;
  std::function<void(HexapodParams&)> spoil;
};

TEST(HexapodModel, InvalidParametersNameTheirKey) {
  const std::vector<BadParamsCase> cases = {
      {"trunk.mass", [](HexapodParams& p) { p.trunk.mass = 0.0; }},
      {"trunk.size[2]", [](HexapodParams& p) { p.trunk.size.z() = -0.01; }},
      {"leg.femur.length", [](HexapodParams& p) { p.leg.femur.length = -0.07; }},
      {"leg.coxa.mass", [](HexapodParams& p) { p.leg.coxa.mass = -1.0; }},
      {"leg.tibia.length",
       [](HexapodParams& p) { p.leg.tibia.length = std::numeric_limits<double>::quiet_NaN(); }},
      {"leg.tibia.limits_deg",
       [](HexapodParams& p) {
         p.leg.tibia.limits = {-0.5, -1.0};
       }},
      {"leg.coxa.limits_deg",
       [](HexapodParams& p) {
         p.leg.coxa.limits = {0.3, 0.3};
       }},
      {"leg.femur.limits_deg",
       [](HexapodParams& p) {
         p.leg.femur.limits = {-4.0, 1.0};
       }},
      {"leg.femur.servo_gain", [](HexapodParams& p) { p.leg.femur.servo.gain = 0.0; }},
      {"leg.tibia.max_torque", [](HexapodParams& p) { p.leg.tibia.servo.max_torque = -1.0; }},
      {"leg.coxa.max_speed_deg_per_s", [](HexapodParams& p) { p.leg.coxa.servo.max_speed = 0; }},
      {"leg.foot.radius", [](HexapodParams& p) { p.leg.foot.radius = 0.0; }},
      {"leg.foot.friction", [](HexapodParams& p) { p.leg.foot.friction = -0.5; }},
      {"mounts.RF.position", [](HexapodParams& p) { p.mounts[kLegRF].position.y() = 0.04; }},
      {"mounts.LM.position", [](HexapodParams& p) { p.mounts[kLegLM].position.y() = 0.0; }},
      {"mounts.LR.yaw_deg",
       [](HexapodParams& p) { p.mounts[kLegLR].yaw = std::numeric_limits<double>::infinity(); }},
      {"nominal_stance.feet.LM", [](HexapodParams& p) { p.stance.feet[kLegLM].y() = 1.0; }},
      {"nominal_stance.feet.LF", [](HexapodParams& p) { p.stance.max_trunk_height = 0.2; }},
      {"nominal_stance", [](HexapodParams& p) { p.stance.min_trunk_height = 0.05; }},
      {"nominal_stance.trunk_height", [](HexapodParams& p) { p.stance.trunk_height = -0.04; }},
      {"servo_error.dead_band_deg", [](HexapodParams& p) { p.servo_error.dead_band = -0.1; }},
      {"servo_error.reference_noise_deg",
       [](HexapodParams& p) { p.servo_error.reference_noise = -0.1; }},
      {"imu.angle_noise_deg", [](HexapodParams& p) { p.imu.angle_noise = -1e-3; }},
  };
  for (const BadParamsCase& bad : cases) {
    HexapodParams params;
    bad.spoil(params);
    try {
      const HexapodModel model(params);
      ADD_FAILURE() << "accepted a model with a bad " << bad.expected_key;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(bad.expected_key), std::string::npos)
          << "message '" << message << "' does not name " << bad.expected_key;
    }
  }
}

TEST(HexapodModel, InvertedLimitsMessageShowsDegrees) {
  HexapodParams params;
  params.leg.femur.limits = {30.0 * kRadiansPerDegree, 10.0 * kRadiansPerDegree};
  try {
    const HexapodModel model(params);
    FAIL() << "inverted limits accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("inverted"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("30"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace foothold
