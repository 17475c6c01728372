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

# No function in src/ or apps/ over 150 lines (universal-ctags reads the lengths).
add_test(NAME FunctionLengthCheck.NoFunctionIsOver150Lines
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-function-length
                 ${PROJECT_SOURCE_DIR})
add_test(NAME FunctionLengthCheck.ReportsALongFunction
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-function-length
                 --self-test)
set_tests_properties(FunctionLengthCheck.NoFunctionIsOver150Lines
                     FunctionLengthCheck.ReportsALongFunction PROPERTIES LABELS layers)

# What each module links, all the way down: the viewer links neither the
# simulator (ODE) nor the experiments, so a replay viewer does not carry a
# physics engine. The closure is read off the targets as configured and
# checked by a script that also proves it can fail.
function(foothold_link_closure target result)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue item)
    while(item MATCHES "^\\$<[A-Z_]+:(.*)>$")  # $<LINK_ONLY:$<BUILD_INTERFACE:x>> -> x
      set(item "${CMAKE_MATCH_1}")
    endwhile()
    if(item STREQUAL "" OR item IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${item})
    if(TARGET ${item})
      get_target_property(aliased ${item} ALIASED_TARGET)
      if(aliased)
        list(APPEND queue ${aliased})
        continue()
      endif()
      foreach(property INTERFACE_LINK_LIBRARIES LINK_LIBRARIES)
        get_target_property(libs ${item} ${property})
        if(libs)
          list(APPEND queue ${libs})
        endif()
      endforeach()
    endif()
  endwhile()
  set(${result} "${seen}" PARENT_SCOPE)
endfunction()
if(TARGET foothold_viewer)
  foothold_link_closure(foothold_viewer viewer_links)
  string(REPLACE ";" "\n" viewer_links "${viewer_links}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/viewer_links.txt "${viewer_links}\n")
  add_test(NAME LayerCheck.TheViewerLinksNeitherTheSimulatorNorTheExperiments
           COMMAND ${CMAKE_COMMAND} -DLINKS=${CMAKE_CURRENT_BINARY_DIR}/viewer_links.txt
                   "-DFORBIDDEN=foothold_sim;foothold_harness;foothold_experiments;PkgConfig::ODE"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_links.cmake)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/links_with_ode.txt "foothold_grid\nPkgConfig::ODE\n")
  add_test(NAME LayerCheck.ReportsAForbiddenLink
           COMMAND ${CMAKE_COMMAND} -DLINKS=${CMAKE_CURRENT_BINARY_DIR}/links_with_ode.txt
                   "-DFORBIDDEN=foothold_sim;PkgConfig::ODE"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/forbidden_links.cmake)
  set_tests_properties(LayerCheck.ReportsAForbiddenLink PROPERTIES
                       PASS_REGULAR_EXPRESSION "links_with_ode.txt: links PkgConfig::ODE")
  set_tests_properties(LayerCheck.TheViewerLinksNeitherTheSimulatorNorTheExperiments
                       LayerCheck.ReportsAForbiddenLink PROPERTIES LABELS layers)
endif()
