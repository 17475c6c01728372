foothold_add_module(terrain
  SOURCES terrain_kind.cpp ground_primitive.cpp rough_terrain.cpp rocky_terrain.cpp
          stairs_terrain.cpp terrain_generator.cpp stepping_stones.cpp rubble_terrain.cpp
          block_field.cpp pit_field.cpp bumpy_slope.cpp family_grounds.cpp mixed_family.cpp
          terrain_family.cpp
  DEPENDS foothold::grid Eigen3::Eigen)
