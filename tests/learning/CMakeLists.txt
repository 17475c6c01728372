foothold_add_test(learning
  SOURCES csv_table_test.cpp decision_surface_test.cpp discretiser_test.cpp
          learning_cli_test.cpp polynomial_basis_test.cpp sample_set_test.cpp
          terrain_input_test.cpp
  DEPENDS foothold::learning nlohmann_json::nlohmann_json)
