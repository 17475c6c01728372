cmake_minimum_required(VERSION 3.25)
project(foothold VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Learned, map-based foothold selection for walking robots")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are static; position-independent code lets a shared object
# (the Python module, a user's plugin) link them.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOOTHOLD_WERROR "Treat compiler warnings as errors" OFF)
option(FOOTHOLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOOTHOLD_BUILD_TESTS "Build the unit tests" ON)
option(FOOTHOLD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FOOTHOLD_BUILD_EXAMPLES "Build (and, with tests, run) the examples" ON)
option(FOOTHOLD_BUILD_PYTHON "Build the Python module (pybind11)" ON)
# The core is what a robot program links: mapping to selection and the
# walking controller, with Eigen, yaml-cpp, nlohmann-json and libpng only.
# No simulator, viewer, command-line tool, tests or benchmarks.
option(FOOTHOLD_CORE_ONLY "Build only the core libraries and the examples" OFF)
# libFuzzer harnesses of the readers (clang only; scripts/fuzz configures them).
option(FOOTHOLD_BUILD_FUZZERS "Build the libFuzzer harnesses in tests/fuzz (clang)" OFF)
if(FOOTHOLD_CORE_ONLY)
  set(FOOTHOLD_BUILD_TESTS OFF)
  set(FOOTHOLD_BUILD_BENCHMARKS OFF)
  set(FOOTHOLD_BUILD_PYTHON OFF)
endif()
include(GNUInstallDirs)

# Warnings and sanitizers apply to every target of the project through this
# interface target, so that no module can forget them.
add_library(foothold_compile_options INTERFACE)
target_compile_options(foothold_compile_options INTERFACE -Wall -Wextra -Wpedantic)
if(FOOTHOLD_WERROR)
  target_compile_options(foothold_compile_options INTERFACE -Werror)
endif()
if(FOOTHOLD_SANITIZE)
  target_compile_options(foothold_compile_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(foothold_compile_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)
if(NOT FOOTHOLD_CORE_ONLY)
  find_package(CLI11 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(Threads REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
  # The learning module grows boosted trees with it; the core alone only
  # evaluates and loads them.
  include(cmake/footholdXGBoost.cmake)
endif()

# foothold_add_module(NAME SOURCES... DEPENDS targets...) defines the library
# foothold_NAME with alias foothold::NAME. Public headers live in
# include/foothold/NAME/.
function(foothold_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(foothold_${name} ${ARG_SOURCES})
  add_library(foothold::${name} ALIAS foothold_${name})
  set_target_properties(foothold_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(foothold_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The warning and sanitizer flags are the project's, not its users':
  # they stay out of the installed targets.
  target_link_libraries(foothold_${name} PUBLIC ${ARG_DEPENDS}
    PRIVATE $<BUILD_INTERFACE:foothold_compile_options> ${ARG_PRIVATE_DEPENDS})
endfunction()

# Modules in layer order (docs/architecture.md): each depends only on earlier ones.
set(FOOTHOLD_CORE_MODULES core grid terrain mapping features learning robot selection control)
set(FOOTHOLD_MODULES ${FOOTHOLD_CORE_MODULES})
if(NOT FOOTHOLD_CORE_ONLY)
  list(APPEND FOOTHOLD_MODULES recording sim harness experiments viewer)
endif()
foreach(module ${FOOTHOLD_MODULES})
  add_subdirectory(src/${module})
endforeach()

if(NOT FOOTHOLD_CORE_ONLY)
  add_subdirectory(apps/foothold)
endif()

enable_testing()
if(FOOTHOLD_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(FOOTHOLD_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(FOOTHOLD_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(FOOTHOLD_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()

if(FOOTHOLD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/FootholdInstall.cmake)
