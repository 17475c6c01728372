foothold_add_test(terrain
  SOURCES terrain_kind_test.cpp ground_primitive_test.cpp rough_terrain_test.cpp
          rocky_terrain_test.cpp stairs_terrain_test.cpp terrain_generator_test.cpp
          terrain_command_test.cpp
  DEPENDS foothold::terrain foothold::grid)
