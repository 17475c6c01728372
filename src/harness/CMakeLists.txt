foothold_add_module(harness
  SOURCES walk_run.cpp fall_cause.cpp shipped_files.cpp parallel_trials.cpp progress_line.cpp
          experiment_seeds.cpp collection_protocol.cpp sample_collector.cpp sample_files.cpp
          sample_journal.cpp sample_collection.cpp record_journal.cpp
  DEPENDS foothold::recording foothold::sim foothold::control foothold::selection foothold::learning
          foothold::mapping foothold::terrain foothold::robot foothold::grid foothold::core
          Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json)
# The collection protocol records the version, and the walk runner finds the
# shipped model in the source tree, else where `cmake --install` puts it.
target_compile_definitions(foothold_harness PRIVATE
  FOOTHOLD_VERSION="${PROJECT_VERSION}" FOOTHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOOTHOLD_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/foothold")
