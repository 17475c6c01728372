foothold_add_module(grid
  SOURCES grid.cpp certainty_grid.cpp map_io.cpp
  DEPENDS foothold::core Eigen3::Eigen
  PRIVATE_DEPENDS PNG::PNG)
