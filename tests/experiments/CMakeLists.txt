foothold_add_test(experiments
  SOURCES walk_run_test.cpp walk_command_test.cpp
          experiment_seeds_test.cpp parallel_trials_test.cpp collection_protocol_test.cpp
          sample_files_test.cpp sample_journal_test.cpp sample_collection_test.cpp
          fig7_evaluation_test.cpp fig7_pipeline_test.cpp findings_test.cpp progress_line_test.cpp
          plot_tool_test.cpp experiment_commands_test.cpp reproduction_test.cpp
          fall_cause_test.cpp gauntlet_test.cpp family_collection_test.cpp shipped_model_test.cpp
          exit_code_contract_test.cpp walk_memory_test.cpp walk_soak_test.cpp
  DEPENDS foothold::experiments foothold::terrain foothold::grid nlohmann_json::nlohmann_json)
