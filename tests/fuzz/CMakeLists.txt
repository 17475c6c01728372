# libFuzzer harnesses for foothold's readers (docs/reliability.md). Built only
# with clang and -DFOOTHOLD_BUILD_FUZZERS=ON, which scripts/fuzz sets up: the
# libraries are compiled with -fsanitize=fuzzer-no-link and the sanitizers,
# each harness links libFuzzer's driver. Seed inputs are in corpus/<harness>/.
#
# The fuzz build is core-only, so the readers of the simulation's engine
# file and of a collection's journal and sidecar and the walk journal, which
# belong to the `sim` and `harness` modules, are compiled into their harness
# from their own source files: none of them touches ODE or runs a walk. The viewer
# recording is one of them too.
find_package(ZLIB REQUIRED)
set(fuzz_targets fuzz_map_csv fuzz_map_png fuzz_config_yaml fuzz_samples_csv fuzz_model_json
    fuzz_walk_path fuzz_collection_files fuzz_recording fuzz_option_values)
set(fuzz_extra_sources_fuzz_config_yaml
    ${PROJECT_SOURCE_DIR}/src/sim/simulation_yaml.cpp
    ${PROJECT_SOURCE_DIR}/src/sim/simulation_params.cpp)
set(fuzz_extra_sources_fuzz_recording ${PROJECT_SOURCE_DIR}/src/recording/walk_recording.cpp)
set(fuzz_extra_sources_fuzz_collection_files
    ${PROJECT_SOURCE_DIR}/src/harness/sample_journal.cpp
    ${PROJECT_SOURCE_DIR}/src/harness/sample_files.cpp
    ${PROJECT_SOURCE_DIR}/src/harness/record_journal.cpp)
foreach(target ${fuzz_targets})
  add_executable(${target} ${target}.cpp ${fuzz_extra_sources_${target}})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE foothold::grid foothold::robot foothold::mapping
    foothold::learning foothold::selection foothold::control foothold_compile_options)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  if(target STREQUAL "fuzz_recording")
    target_link_libraries(${target} PRIVATE ZLIB::ZLIB)
  endif()
endforeach()
