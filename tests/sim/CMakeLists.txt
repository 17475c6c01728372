foothold_add_test(sim
  SOURCES heightfield_test.cpp friction_test.cpp hexapod_simulation_test.cpp simulation_yaml_test.cpp
  DEPENDS foothold::sim foothold::control Threads::Threads foothold::robot foothold::grid)
