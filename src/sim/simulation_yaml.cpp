#include "foothold/sim/simulation_yaml.hpp"

#include <string>

#include "foothold/core/text_file.hpp"
#include "foothold/core/yaml_reader.hpp"

namespace foothold {

SimulationParams parseSimulationParams(std::string_view yaml_text, std::string_view source) {
  YamlSection root = YamlSection::parse(yaml_text, std::string(source));
  SimulationParams p;
  root.read("time_step", p.time_step);
  root.read("direct_solver", p.direct_solver);
  root.read("solver_iterations", p.solver_iterations);
  root.read("solver_relaxation", p.solver_relaxation);
  root.read("erp", p.erp);
  root.read("cfm", p.cfm);

  root.read("contact_erp", p.contact_erp);
  root.read("contact_cfm", p.contact_cfm);
  root.read("max_contacts_per_foot", p.max_contacts_per_foot);
  root.read("servo_frame_period", p.servo_frame_period);

  root.readDegrees("fall_angle_deg", p.fall_angle);
  root.read("trunk_contact_tolerance", p.trunk_contact_tolerance);
  root.read("trunk_sample_spacing", p.trunk_sample_spacing);
  root.read("edge_margin", p.edge_margin);
  root.read("max_linear_speed", p.max_linear_speed);
  root.read("max_angular_speed", p.max_angular_speed);
  root.finish();
  root.withSource([&] { p.validate(); });
  return p;
}

SimulationParams loadSimulationParams(const std::filesystem::path& path) {
  return parseSimulationParams(readTextFile(path, "simulation file"), path.filename().string());
}

}  // namespace foothold
