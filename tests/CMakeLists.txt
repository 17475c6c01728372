# foothold_add_test(MODULE SOURCES... DEPENDS targets...) builds one GoogleTest
# program per module, foothold_MODULE_tests, and registers every test case
# with ctest.
function(foothold_add_test module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(foothold_${module}_tests ${ARG_SOURCES})
  target_include_directories(foothold_${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(foothold_${module}_tests PRIVATE ${ARG_DEPENDS}
    GTest::gtest GTest::gtest_main foothold_compile_options)
  target_compile_definitions(foothold_${module}_tests PRIVATE
    FOOTHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FOOTHOLD_CLI_PATH="$<TARGET_FILE:foothold>")
  gtest_discover_tests(foothold_${module}_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${module})
endfunction()

file(GLOB module_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
# tests/fuzz is its own clang build (FOOTHOLD_BUILD_FUZZERS, scripts/fuzz).
list(FILTER module_dirs EXCLUDE REGEX "/fuzz$")
foreach(dir ${module_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The layers of docs/architecture.md: no module includes a header of a module
# above it (and the check itself can fail).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME LayerCheck.NoModuleIncludesAModuleAboveIt
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers
                 ${PROJECT_SOURCE_DIR})
add_test(NAME LayerCheck.ReportsAnUpwardInclude
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers --self-test)
set_tests_properties(LayerCheck.NoModuleIncludesAModuleAboveIt LayerCheck.ReportsAnUpwardInclude
                     PROPERTIES LABELS layers)
