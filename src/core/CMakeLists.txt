# yaml-cpp is private: yaml_reader.hpp names no yaml-cpp type, so the modules
# that read configurations link it through core without compiling against it.
foothold_add_module(core
  SOURCES atomic_file.cpp csv_table.cpp directories.cpp number_list.cpp text_file.cpp
          yaml_reader.cpp
  DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS yaml-cpp)
