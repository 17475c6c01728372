foothold_add_module(experiments
  SOURCES walk_run.cpp
          experiment_seeds.cpp parallel_trials.cpp collection_protocol.cpp sample_collector.cpp
          sample_files.cpp sample_journal.cpp sample_collection.cpp progress_line.cpp
          fig7_evaluation.cpp fig7_pipeline.cpp plot_tool.cpp rocky_scenario.cpp
          findings.cpp reproduction.cpp reproduction_figures.cpp paper_findings.cpp
          reproduction_report.cpp shipped_files.cpp fall_cause.cpp gauntlet.cpp model_training.cpp
  DEPENDS foothold::recording foothold::sim foothold::control foothold::selection foothold::learning
          foothold::mapping foothold::terrain foothold::robot foothold::grid foothold::core
          Eigen3::Eigen Threads::Threads
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json fmt::fmt)
# The experiments record the version in their protocols and find the shipped
# model and scripts/plots in the source tree, else where `cmake --install`
# puts them, unless told otherwise.
target_compile_definitions(foothold_experiments PRIVATE
  FOOTHOLD_VERSION="${PROJECT_VERSION}" FOOTHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOOTHOLD_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/foothold")
