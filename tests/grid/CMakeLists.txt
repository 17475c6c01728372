foothold_add_test(grid
  SOURCES grid_test.cpp certainty_grid_test.cpp map_io_test.cpp
  DEPENDS foothold::grid)
