foothold_add_test(features
  SOURCES terrain_coefficients_test.cpp terrain_descriptors_test.cpp arccos_test.cpp
          arctan_test.cpp features_command_test.cpp
  DEPENDS foothold::features)
# arccos_test and arctan_test check the module's private arccos and arctan
# (src/features/arccos.hpp, arctan.hpp).
target_include_directories(foothold_features_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
