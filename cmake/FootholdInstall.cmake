# What `cmake --install` puts under the prefix (docs/installing.md):
#   include/foothold/<module>/      the public headers
#   lib/libfoothold_<module>.a      the libraries (static, position-independent)
#   lib/cmake/foothold/             footholdConfig.cmake, its version file and
#                                   the exported targets foothold::<module> and
#                                   the umbrella foothold::foothold
#   lib/pkgconfig/foothold.pc       the same libraries for pkg-config
#   bin/foothold                    the command-line tool (full build)
#   share/foothold/                 the shipped model, configs and figure script
# The viewer module is the command-line tool's window and is not installed as
# a library.
include(CMakePackageConfigHelpers)

set(foothold_installed_modules ${FOOTHOLD_MODULES})
list(REMOVE_ITEM foothold_installed_modules viewer)

set(foothold_installed_targets)
foreach(module ${foothold_installed_modules})
  list(APPEND foothold_installed_targets foothold_${module})
  install(DIRECTORY include/foothold/${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/foothold)
endforeach()

# foothold::foothold links every installed module.
add_library(foothold_umbrella INTERFACE)
add_library(foothold::foothold ALIAS foothold_umbrella)
set_target_properties(foothold_umbrella PROPERTIES EXPORT_NAME foothold)
target_link_libraries(foothold_umbrella INTERFACE ${foothold_installed_targets})

install(TARGETS ${foothold_installed_targets} foothold_umbrella EXPORT footholdTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(foothold_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/foothold)
install(EXPORT footholdTargets NAMESPACE foothold:: DESTINATION ${foothold_cmake_dir})

# The config file finds what the static libraries link privately.
if(FOOTHOLD_CORE_ONLY)
  set(FOOTHOLD_CONFIG_WITH_SIMULATOR OFF)
else()
  set(FOOTHOLD_CONFIG_WITH_SIMULATOR ON)
endif()
configure_package_config_file(cmake/footholdConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/footholdConfig.cmake INSTALL_DESTINATION ${foothold_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/footholdConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/footholdConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/footholdConfigVersion.cmake
              cmake/footholdXGBoost.cmake
        DESTINATION ${foothold_cmake_dir})

# pkg-config: the libraries from the top layer down, so that a static link
# resolves, then the packages they need.
set(foothold_pc_libs)
set(foothold_top_down ${foothold_installed_modules})
list(REVERSE foothold_top_down)
foreach(module ${foothold_top_down})
  string(APPEND foothold_pc_libs " -lfoothold_${module}")
endforeach()
set(foothold_pc_requires "eigen3 yaml-cpp libpng")
if(NOT FOOTHOLD_CORE_ONLY)
  string(APPEND foothold_pc_requires " ode fmt zlib")
  # XGBoost has no pkg-config file: the learning module's library by name.
  string(APPEND foothold_pc_libs " -lxgboost -pthread")
endif()
# The file finds its prefix from its own place, so an installed tree can move.
file(RELATIVE_PATH foothold_pc_to_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" foothold_pc_to_prefix "${foothold_pc_to_prefix}")
configure_file(cmake/foothold.pc.in ${CMAKE_CURRENT_BINARY_DIR}/foothold.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/foothold.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(FILES models/learned.json DESTINATION ${CMAKE_INSTALL_DATADIR}/foothold/models)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/foothold/configs)
if(TARGET foothold)
  install(TARGETS foothold RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(PROGRAMS scripts/plots DESTINATION ${CMAKE_INSTALL_DATADIR}/foothold/scripts)
  install(PROGRAMS scripts/slurm/collect.sbatch scripts/slurm/local-cluster
          DESTINATION ${CMAKE_INSTALL_DATADIR}/foothold/scripts/slurm)
endif()
