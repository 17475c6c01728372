foothold_add_test(harness
  SOURCES walk_run_test.cpp experiment_seeds_test.cpp parallel_trials_test.cpp
          collection_protocol_test.cpp progress_line_test.cpp fall_cause_test.cpp
          walk_memory_test.cpp walk_soak_test.cpp sample_files_test.cpp sample_journal_test.cpp
          sample_collection_test.cpp family_collection_test.cpp
  DEPENDS foothold::harness foothold::terrain foothold::grid nlohmann_json::nlohmann_json)
