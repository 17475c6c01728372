foothold_add_module(terrain
  SOURCES terrain_kind.cpp ground_primitive.cpp rough_terrain.cpp rocky_terrain.cpp
          stairs_terrain.cpp terrain_generator.cpp
  DEPENDS foothold::grid Eigen3::Eigen)
