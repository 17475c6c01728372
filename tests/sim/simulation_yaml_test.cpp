#include "foothold/sim/simulation_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

void expectSameParams(const SimulationParams& a, const SimulationParams& b) {
  EXPECT_DOUBLE_EQ(a.time_step, b.time_step);
  EXPECT_EQ(a.solver_iterations, b.solver_iterations);
  EXPECT_EQ(a.direct_solver, b.direct_solver);
  EXPECT_DOUBLE_EQ(a.solver_relaxation, b.solver_relaxation);
  EXPECT_DOUBLE_EQ(a.erp, b.erp);
  EXPECT_DOUBLE_EQ(a.cfm, b.cfm);
  EXPECT_DOUBLE_EQ(a.contact_erp, b.contact_erp);
  EXPECT_DOUBLE_EQ(a.contact_cfm, b.contact_cfm);
  EXPECT_EQ(a.max_contacts_per_foot, b.max_contacts_per_foot);
  EXPECT_DOUBLE_EQ(a.servo_frame_period, b.servo_frame_period);
  EXPECT_NEAR(a.fall_angle, b.fall_angle, 1e-15);
  EXPECT_DOUBLE_EQ(a.trunk_contact_tolerance, b.trunk_contact_tolerance);
  EXPECT_DOUBLE_EQ(a.trunk_sample_spacing, b.trunk_sample_spacing);
  EXPECT_DOUBLE_EQ(a.edge_margin, b.edge_margin);
  EXPECT_DOUBLE_EQ(a.max_linear_speed, b.max_linear_speed);
  EXPECT_DOUBLE_EQ(a.max_angular_speed, b.max_angular_speed);
}

// The shipped file documents the defaults: it must say exactly what the code does.
TEST(SimulationYaml, ShippedFileHoldsTheDefaults) {
  const SimulationParams p =
      loadSimulationParams(std::string(FOOTHOLD_SOURCE_DIR) + "/configs/simulation.yaml");
  expectSameParams(p, SimulationParams{});
}

TEST(SimulationYaml, DefaultIsTheDirectSolverAt150Hz) {
  const SimulationParams p;
  EXPECT_TRUE(p.direct_solver);
  EXPECT_NEAR(p.time_step, 1.0 / 150.0, 1e-15);
  // Three steps per servo frame, so that the reference noise keeps its rate.
  EXPECT_NEAR(p.servo_frame_period / p.time_step, 3.0, 1e-9);
}

TEST(SimulationYaml, ShippedQuickStepProfileIsTheIterativeSolverAt1kHz) {
  const SimulationParams p =
      loadSimulationParams(std::string(FOOTHOLD_SOURCE_DIR) + "/configs/simulation-quickstep.yaml");
  EXPECT_FALSE(p.direct_solver);
  EXPECT_DOUBLE_EQ(p.time_step, 0.001);
  EXPECT_EQ(p.solver_iterations, 20);
  EXPECT_DOUBLE_EQ(p.solver_relaxation, 1.3);
}

TEST(SimulationYaml, EmptyDocumentKeepsDefaults) {
  expectSameParams(parseSimulationParams(""), SimulationParams{});
}

TEST(SimulationYaml, ReadsEveryKindOfValue) {
  const SimulationParams p = parseSimulationParams(
      "time_step: 0.002\nsolver_iterations: 12\ndirect_solver: true\nfall_angle_deg: 30\n"
      "max_contacts_per_foot: 1\nservo_frame_period: 0.01\n");
  EXPECT_DOUBLE_EQ(p.time_step, 0.002);
  EXPECT_EQ(p.solver_iterations, 12);
  EXPECT_TRUE(p.direct_solver);
  EXPECT_NEAR(p.fall_angle, std::numbers::pi / 6.0, 1e-15);
  EXPECT_EQ(p.max_contacts_per_foot, 1);
  EXPECT_DOUBLE_EQ(p.servo_frame_period, 0.01);
  EXPECT_DOUBLE_EQ(p.erp, SimulationParams{}.erp);  // untouched keys keep their defaults
}

void expectError(const std::string& yaml, const std::string& fragment) {
  try {
    (void)parseSimulationParams(yaml, "sim.yaml");
    FAIL() << "accepted: " << yaml;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("sim.yaml: "), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(SimulationYaml, RejectsBadInput) {
  expectError("solver_iteration: 20\n", "solver_iteration: unknown key");
  expectError("solver_iterations: 12.5\n", "solver_iterations: must be an integer");
  expectError("solver_iterations: 0\n", "solver_iterations");
  expectError("time_step: fast\n", "time_step: must be a number");
  expectError("time_step: .nan\n", "time_step: must be a finite number");
  expectError("cfm: .inf\n", "cfm: must be a finite number");
  expectError("time_step: 0.05\n", "time_step");
  expectError("direct_solver: maybe\n", "direct_solver: must be true or false");
  expectError("fall_angle_deg: 120\n", "fall_angle");
  expectError("erp: [0.2]\n", "erp: must be a number");
  expectError("- 1\n- 2\n", "document must be a mapping");
  expectError("time_step: [\n", "not valid YAML");
  expectError("servo_frame_period: 0.0005\n", "servo_frame_period");
}

TEST(SimulationYaml, MissingFileIsAnInputError) {
  EXPECT_THROW((void)loadSimulationParams("/nonexistent/simulation.yaml"), InputError);
}

}  // namespace
}  // namespace foothold
