#include "foothold/robot/hexapod_yaml.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"
#include "foothold/robot/leg_kinematics.hpp"

namespace foothold {
namespace {

constexpr double kTolerance = 1e-12;

const std::filesystem::path kConfigs = std::filesystem::path(FOOTHOLD_SOURCE_DIR) / "configs";

void expectSameJoint(const JointParams& a, const JointParams& b, const std::string& what) {
  EXPECT_NEAR(a.length, b.length, kTolerance) << what;
  EXPECT_NEAR(a.mass, b.mass, kTolerance) << what;
  EXPECT_NEAR(a.limits.min, b.limits.min, kTolerance) << what;
  EXPECT_NEAR(a.limits.max, b.limits.max, kTolerance) << what;
  EXPECT_NEAR(a.servo.gain, b.servo.gain, kTolerance) << what;
  EXPECT_NEAR(a.servo.max_torque, b.servo.max_torque, kTolerance) << what;
  EXPECT_NEAR(a.servo.max_speed, b.servo.max_speed, 1e-3) << what;  // 300°/s vs 5.236 rad/s
}

TEST(HexapodYaml, RagnoFileMatchesTheBuiltInDefaults) {
  const HexapodParams file = loadHexapodParams(kConfigs / "ragno.yaml");
  const HexapodParams code;
  EXPECT_EQ(file.name, code.name);
  EXPECT_TRUE(file.trunk.size.isApprox(code.trunk.size, kTolerance));
  EXPECT_NEAR(file.trunk.mass, code.trunk.mass, kTolerance);
  expectSameJoint(file.leg.coxa, code.leg.coxa, "coxa");
  expectSameJoint(file.leg.femur, code.leg.femur, "femur");
  expectSameJoint(file.leg.tibia, code.leg.tibia, "tibia");
  EXPECT_NEAR(file.leg.foot.radius, code.leg.foot.radius, kTolerance);
  EXPECT_NEAR(file.leg.foot.friction, code.leg.foot.friction, kTolerance);
  for (int leg = 0; leg < kLegCount; ++leg) {
    const auto i = static_cast<std::size_t>(leg);
    EXPECT_TRUE(file.mounts[i].position.isApprox(code.mounts[i].position, kTolerance))
        << legName(leg);
    EXPECT_NEAR(file.mounts[i].yaw, code.mounts[i].yaw, kTolerance) << legName(leg);
    EXPECT_TRUE(file.stance.feet[i].isApprox(code.stance.feet[i], kTolerance)) << legName(leg);
  }
  EXPECT_NEAR(file.stance.trunk_height, code.stance.trunk_height, kTolerance);
  EXPECT_NEAR(file.stance.min_trunk_height, code.stance.min_trunk_height, kTolerance);
  EXPECT_NEAR(file.stance.max_trunk_height, code.stance.max_trunk_height, kTolerance);
  EXPECT_NEAR(file.servo_error.dead_band, code.servo_error.dead_band, kTolerance);
  EXPECT_NEAR(file.servo_error.reference_noise, code.servo_error.reference_noise, kTolerance);
  EXPECT_NEAR(file.imu.angle_noise, code.imu.angle_noise, kTolerance);

  const HexapodModel model = loadHexapodModel(kConfigs / "ragno.yaml");
  EXPECT_NEAR(model.totalMass(), 2.155, kTolerance);
}

TEST(HexapodYaml, SecondRobotWithOtherDimensionsLoads) {
  const HexapodModel messor = loadHexapodModel(kConfigs / "messor.yaml");
  const HexapodModel ragno;
  EXPECT_NE(messor.name(), ragno.name());
  EXPECT_NEAR(messor.totalMass(), 4.5, 1e-9);
  EXPECT_GT(messor.leg().tibia.length, ragno.leg().tibia.length);
  EXPECT_GE(messor.trunk().size.x(), 0.3);
  // Its own nominal stance is reachable with its own geometry, on every leg.
  for (int leg = 0; leg < kLegCount; ++leg) {
    const IKResult ik = solveLegIK(messor, leg, messor.nominalFootInTrunk(leg));
    EXPECT_TRUE(ik.ok) << legName(leg) << ": " << toString(ik.reason);
    EXPECT_TRUE(legFK(messor, leg, ik.angles).isApprox(messor.nominalFootInTrunk(leg), 1e-9));
    // Ragno's legs are too short for the bigger robot's stance.
    EXPECT_FALSE(solveLegIK(ragno, leg, messor.nominalFootInTrunk(leg)).ok) << legName(leg);
  }
}

YAML::Node ragnoNode() {
  return YAML::LoadFile((kConfigs / "ragno.yaml").string());
}

std::string errorOf(const std::function<void(YAML::Node&)>& spoil) {
  YAML::Node root = ragnoNode();
  spoil(root);
  YAML::Emitter out;
  out << root;
  try {
    (void)parseHexapodModel(out.c_str(), "spoilt.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

struct BadYamlCase {
  std::string description;
  std::string expected_in_message;
  std::function<void(YAML::Node&)> spoil;
};

TEST(HexapodYaml, BadFilesAreInputErrorsNamingTheKey) {
  const std::vector<BadYamlCase> cases = {
      {"unknown top-level key", "wheels: unknown key", [](YAML::Node& r) { r["wheels"] = 4; }},
      {"unknown nested key", "leg.femur.colour: unknown key",
       [](YAML::Node& r) { r["leg"]["femur"]["colour"] = "red"; }},
      {"unknown leg name", "mounts.LX: unknown key",
       [](YAML::Node& r) { r["mounts"]["LX"] = r["mounts"]["LF"]; }},
      {"unknown optional-section key", "imu.rate_hz: unknown key",
       [](YAML::Node& r) { r["imu"]["rate_hz"] = 100; }},
      {"negative length", "leg.tibia.length: must be a finite number > 0",
       [](YAML::Node& r) { r["leg"]["tibia"]["length"] = -0.11; }},
      {"zero mass", "leg.coxa.mass: must be a finite number > 0",
       [](YAML::Node& r) { r["leg"]["coxa"]["mass"] = 0.0; }},
      {"missing scalar", "trunk.mass: missing required key",
       [](YAML::Node& r) { r["trunk"].remove("mass"); }},
      {"missing mount", "mounts.RR: missing required key",
       [](YAML::Node& r) { r["mounts"].remove("RR"); }},
      {"missing section", "nominal_stance: missing required key",
       [](YAML::Node& r) { r.remove("nominal_stance"); }},
      {"inverted limits", "leg.femur.limits_deg: inverted joint limits",
       [](YAML::Node& r) {
         r["leg"]["femur"]["limits_deg"][0] = 100;
         r["leg"]["femur"]["limits_deg"][1] = -20;
       }},
      {"not a number", "leg.femur.length: must be a number",
       [](YAML::Node& r) { r["leg"]["femur"]["length"] = "long"; }},
      {"non-finite number", "trunk.mass: must be a finite number",
       [](YAML::Node& r) { r["trunk"]["mass"] = ".nan"; }},
      {"wrong list length", "trunk.size: must be a list of 3 numbers",
       [](YAML::Node& r) { r["trunk"]["size"].push_back(0.1); }},
      {"list instead of map", "leg.foot: must be a mapping",
       [](YAML::Node& r) {
         r["leg"]["foot"] = std::vector<double>{1.0, 2.0};
       }},
      {"left leg on the right", "mounts.LM.position",
       [](YAML::Node& r) { r["mounts"]["LM"]["position"][1] = -0.04; }},
      {"unreachable stance", "nominal_stance.feet.RM: not reachable",
       [](YAML::Node& r) { r["nominal_stance"]["feet"]["RM"][1] = -0.5; }},
  };
  for (const BadYamlCase& bad : cases) {
    const std::string message = errorOf(bad.spoil);
    EXPECT_NE(message.find(bad.expected_in_message), std::string::npos)
        << bad.description << ": got '" << message << "'";
    EXPECT_EQ(message.rfind("spoilt.yaml: ", 0), 0u) << bad.description << ": " << message;
  }
}

TEST(HexapodYaml, UnchangedNodeParses) {
  // The spoil harness itself must accept the untouched file, or every
  // case above would pass for the wrong reason.
  EXPECT_EQ(errorOf([](YAML::Node&) {}), "");
}

TEST(HexapodYaml, OptionalSectionsFallBackToDefaults) {
  YAML::Node root = ragnoNode();
  root.remove("servo_error");
  root["imu"] = YAML::Node(YAML::NodeType::Map);
  root["leg"]["foot"]["friction"] = 0.9;
  YAML::Emitter out;
  out << root;
  const HexapodParams params = parseHexapodParams(out.c_str());
  const HexapodParams defaults;
  EXPECT_NEAR(params.leg.foot.friction, 0.9, kTolerance);
  EXPECT_NEAR(params.servo_error.dead_band, defaults.servo_error.dead_band, kTolerance);
  EXPECT_NEAR(params.imu.angle_noise, defaults.imu.angle_noise, kTolerance);
}

TEST(HexapodYaml, UnreadableInputIsAnInputError) {
  EXPECT_THROW((void)loadHexapodModel(kConfigs / "no-such-robot.yaml"), InputError);
  EXPECT_THROW((void)parseHexapodModel("trunk: [unclosed"), InputError);
  EXPECT_THROW((void)parseHexapodModel(""), InputError);
  EXPECT_THROW((void)parseHexapodModel("- a list\n- not a map\n"), InputError);
}

}  // namespace
}  // namespace foothold
