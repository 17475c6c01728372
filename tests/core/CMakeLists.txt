foothold_add_test(core
  SOURCES atomic_file_test.cpp csv_table_test.cpp first_repeat_test.cpp fnv1a_test.cpp
          text_file_test.cpp
          yaml_reader_test.cpp
  DEPENDS foothold::core)
