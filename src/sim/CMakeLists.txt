foothold_add_module(sim
  SOURCES ode_runtime.cpp ode_terrain.cpp terrain_contact.cpp simulation_params.cpp simulation_yaml.cpp
          hexapod_simulation.cpp sliding_block.cpp
  DEPENDS foothold::robot foothold::grid Eigen3::Eigen
  PRIVATE_DEPENDS PkgConfig::ODE)
