#include "foothold/sim/simulation_params.hpp"

#include <cmath>
#include <string>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok) {
    throw InputError(std::string("simulation parameter ") + field + ": must be " + rule + ", got " +
                     std::to_string(value));
  }
}

}  // namespace

void SimulationParams::validate() const {
  require(std::isfinite(time_step) && time_step > 0.0 && time_step <= 0.01, "time_step", time_step,
          "in (0, 0.01] s");
  require(solver_iterations >= 1 && solver_iterations <= 1000, "solver_iterations",
          solver_iterations, "in 1..1000");
  require(solver_relaxation > 0.0 && solver_relaxation < 2.0, "solver_relaxation",
          solver_relaxation, "in (0, 2)");
  require(erp > 0.0 && erp <= 1.0, "erp", erp, "in (0, 1]");
  require(std::isfinite(cfm) && cfm >= 0.0, "cfm", cfm, ">= 0");
  require(contact_erp > 0.0 && contact_erp <= 1.0, "contact_erp", contact_erp, "in (0, 1]");
  require(std::isfinite(contact_cfm) && contact_cfm >= 0.0, "contact_cfm", contact_cfm, ">= 0");
  require(max_contacts_per_foot >= 1 && max_contacts_per_foot <= 8, "max_contacts_per_foot",
          max_contacts_per_foot, "in 1..8");
  require(std::isfinite(servo_frame_period) && servo_frame_period >= time_step,
          "servo_frame_period", servo_frame_period, ">= time_step");
  require(fall_angle > 0.0 && fall_angle <= 0.5 * 3.141592653589793 + 1e-12, "fall_angle",
          fall_angle, "in (0, pi/2] rad");
  require(std::isfinite(trunk_contact_tolerance) && trunk_contact_tolerance >= 0.0,
          "trunk_contact_tolerance", trunk_contact_tolerance, ">= 0 m");
  require(std::isfinite(trunk_sample_spacing) && trunk_sample_spacing > 0.0, "trunk_sample_spacing",
          trunk_sample_spacing, "> 0 m");
  require(std::isfinite(edge_margin) && edge_margin >= 0.0, "edge_margin", edge_margin, ">= 0 m");
  require(std::isfinite(max_linear_speed) && max_linear_speed > 0.0, "max_linear_speed",
          max_linear_speed, "> 0 m/s");
  require(std::isfinite(max_angular_speed) && max_angular_speed > 0.0, "max_angular_speed",
          max_angular_speed, "> 0 rad/s");
}

}  // namespace foothold
