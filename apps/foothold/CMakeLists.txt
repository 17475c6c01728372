# The command-line tool. Each subcommand lives in commands/<name>_command.cpp
# and registers itself through commands.hpp; main.cpp only dispatches.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(foothold main.cpp cli_support.cpp ${command_sources})
target_include_directories(foothold PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(app_modules core grid terrain mapping features learning selection robot control recording sim harness experiments viewer)
foreach(module ${app_modules})
  if(TARGET foothold_${module})
    target_link_libraries(foothold PRIVATE foothold::${module})
  endif()
endforeach()
target_link_libraries(foothold PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  foothold_compile_options)
target_compile_definitions(foothold PRIVATE FOOTHOLD_VERSION="${PROJECT_VERSION}")
