# One Google Benchmark program per file: bench/<name>_bench.cpp builds
# foothold_<name>_bench. Run them all with scripts/bench.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(foothold_${name} ${source})
  foreach(module core grid terrain mapping features learning selection robot control recording sim harness experiments)
    if(TARGET foothold_${module})
      target_link_libraries(foothold_${name} PRIVATE foothold::${module})
    endif()
  endforeach()
  # Only the viewer's benchmark links OpenGL (foothold::viewer).
  if(name STREQUAL "viewer_bench")
    target_link_libraries(foothold_${name} PRIVATE foothold::viewer)
  endif()
  target_link_libraries(foothold_${name} PRIVATE benchmark::benchmark foothold_compile_options)
  # Benchmarks that read shipped files (models/) find them in the source tree.
  target_compile_definitions(foothold_${name} PRIVATE FOOTHOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
