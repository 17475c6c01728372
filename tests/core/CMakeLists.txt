foothold_add_test(core
  SOURCES atomic_file_test.cpp text_file_test.cpp
  DEPENDS foothold::core)
