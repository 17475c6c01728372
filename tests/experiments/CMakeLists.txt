foothold_add_test(experiments
  SOURCES walk_command_test.cpp fig7_evaluation_test.cpp fig7_pipeline_test.cpp findings_test.cpp
          plot_tool_test.cpp experiment_commands_test.cpp reproduction_test.cpp gauntlet_test.cpp
          gauntlet_comparison_test.cpp
          shipped_model_test.cpp exit_code_contract_test.cpp model_training_test.cpp
  DEPENDS foothold::experiments foothold::terrain foothold::grid nlohmann_json::nlohmann_json)
