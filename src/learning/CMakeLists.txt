foothold_add_module(learning
  SOURCES csv_table.cpp decision_surface.cpp decision_surface_json.cpp discretiser.cpp
          polynomial_basis.cpp sample_set.cpp terrain_input.cpp
  DEPENDS foothold::features Eigen3::Eigen
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
