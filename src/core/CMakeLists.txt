foothold_add_module(core
  SOURCES atomic_file.cpp csv_table.cpp directories.cpp number_list.cpp text_file.cpp
  DEPENDS Eigen3::Eigen)
