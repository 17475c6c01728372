foothold_add_test(terrain
  SOURCES terrain_kind_test.cpp ground_primitive_test.cpp rough_terrain_test.cpp
          rocky_terrain_test.cpp stairs_terrain_test.cpp terrain_generator_test.cpp
          stepping_stones_test.cpp rubble_terrain_test.cpp block_field_test.cpp
          pit_field_test.cpp bumpy_slope_test.cpp terrain_family_test.cpp
          terrain_command_test.cpp
  DEPENDS foothold::terrain foothold::grid)
