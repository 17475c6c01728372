foothold_add_module(core
  SOURCES atomic_file.cpp text_file.cpp
  DEPENDS Eigen3::Eigen)
