foothold_add_test(experiments
  SOURCES walk_run_test.cpp walk_command_test.cpp
  DEPENDS foothold::experiments foothold::terrain foothold::grid nlohmann_json::nlohmann_json)
