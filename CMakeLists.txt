cmake_minimum_required(VERSION 3.25)
project(foothold VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Learned, map-based foothold selection for walking robots")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOOTHOLD_WERROR "Treat compiler warnings as errors" OFF)
option(FOOTHOLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOOTHOLD_BUILD_TESTS "Build the unit tests" ON)
option(FOOTHOLD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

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
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# foothold_add_module(NAME SOURCES... DEPENDS targets...) defines the library
# foothold_NAME with alias foothold::NAME. Public headers live in
# include/foothold/NAME/.
function(foothold_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(foothold_${name} ${ARG_SOURCES})
  add_library(foothold::${name} ALIAS foothold_${name})
  target_include_directories(foothold_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
  target_link_libraries(foothold_${name} PUBLIC ${ARG_DEPENDS}
    PRIVATE foothold_compile_options ${ARG_PRIVATE_DEPENDS})
endfunction()

# Modules in layer order (docs/architecture.md): each depends only on earlier ones.
foreach(module core grid terrain mapping features learning robot selection control sim experiments viewer)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()

add_subdirectory(apps/foothold)

if(FOOTHOLD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()

if(FOOTHOLD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
