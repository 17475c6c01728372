# libFuzzer harnesses for foothold's readers (docs/reliability.md). Built only
# with clang and -DFOOTHOLD_BUILD_FUZZERS=ON, which scripts/fuzz sets up: the
# libraries are compiled with -fsanitize=fuzzer-no-link and the sanitizers,
# each harness links libFuzzer's driver. Seed inputs are in corpus/<harness>/.
set(fuzz_targets fuzz_map_csv fuzz_map_png fuzz_config_yaml fuzz_samples_csv fuzz_model_json
    fuzz_walk_path)
foreach(target ${fuzz_targets})
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE foothold::grid foothold::robot foothold::mapping
    foothold::learning foothold::control foothold_compile_options)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
