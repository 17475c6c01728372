# Small programs that show the library API; each is built and run as a test.
# They need only the core modules (FOOTHOLD_CORE_ONLY builds them too).
file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${example_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE foothold::terrain foothold::mapping
    foothold::learning foothold::selection foothold::control foothold_compile_options)
  # The shipped learned model is read from the source tree.
  target_compile_definitions(example_${name} PRIVATE FOOTHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME example.${name} COMMAND example_${name})
  set_tests_properties(example.${name} PROPERTIES LABELS examples)
endforeach()
