foothold_add_module(experiments
  SOURCES fig7_evaluation.cpp fig7_pipeline.cpp plot_tool.cpp rocky_scenario.cpp findings.cpp
          reproduction.cpp reproduction_figures.cpp paper_findings.cpp reproduction_report.cpp
          gauntlet.cpp gauntlet_comparison.cpp gauntlet_journal.cpp model_training.cpp
          rocky_journal.cpp
  DEPENDS foothold::harness foothold::recording foothold::sim foothold::control
          foothold::selection foothold::learning foothold::mapping foothold::terrain
          foothold::robot foothold::grid foothold::core Eigen3::Eigen
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json fmt::fmt)
# The reproduction report records the version.
target_compile_definitions(foothold_experiments PRIVATE FOOTHOLD_VERSION="${PROJECT_VERSION}")
