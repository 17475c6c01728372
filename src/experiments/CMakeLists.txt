foothold_add_module(experiments
  SOURCES walk_run.cpp
  DEPENDS foothold::sim foothold::control foothold::selection foothold::learning
          foothold::mapping foothold::terrain foothold::robot foothold::grid foothold::core
          Eigen3::Eigen Threads::Threads
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
