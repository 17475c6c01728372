# The Python module: the package `foothold` (pure-Python layer foothold/__init__.py
# over the extension foothold._foothold), built into BUILD/python so that
# PYTHONPATH=BUILD/python finds it, and installed into the interpreter's
# site-packages path under the prefix (docs/python.md).

# An ASan-instrumented extension cannot be loaded into an uninstrumented
# python3 (the sanitizer runtime must come first in the process), so a
# sanitizer build has no Python module and no Python tests.
if(FOOTHOLD_SANITIZE)
  message(STATUS "foothold: Python module not built under FOOTHOLD_SANITIZE")
  return()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND)
  message(WARNING
    "foothold: Python module not built: ${Python3_EXECUTABLE} lacks the development files or "
    "numpy (Debian: python3-dev python3-numpy; another interpreter: -DPython3_EXECUTABLE=PATH; "
    "no module: -DFOOTHOLD_BUILD_PYTHON=OFF)")
  return()
endif()
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(WARNING "foothold: Python module not built: pybind11 not found (Debian: pybind11-dev)")
  return()
endif()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/foothold)
pybind11_add_module(foothold_python MODULE NO_EXTRAS
  module.cpp
  map_bindings.cpp
  terrain_bindings.cpp
  features_bindings.cpp
  mapping_bindings.cpp
  learning_bindings.cpp
  selection_bindings.cpp
  walk_bindings.cpp)
set_target_properties(foothold_python PROPERTIES
  OUTPUT_NAME _foothold
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(foothold_python PRIVATE foothold::experiments
  $<BUILD_INTERFACE:foothold_compile_options>)
target_compile_definitions(foothold_python PRIVATE FOOTHOLD_VERSION="${PROJECT_VERSION}")

# The pure-Python layer sits beside the extension, as it will when installed.
set(python_sources ${CMAKE_CURRENT_SOURCE_DIR}/foothold/__init__.py)
set(python_copies)
foreach(source ${python_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${package_dir}/${name}
    DEPENDS ${source} VERBATIM)
  list(APPEND python_copies ${package_dir}/${name})
endforeach()
target_sources(foothold_python PRIVATE ${python_copies})

# Install destination: the interpreter's site-packages path relative to its
# own prefix (Debian: lib/python3/dist-packages), so that --prefix moves it.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.prefix)"
                OUTPUT_VARIABLE python_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
file(RELATIVE_PATH python_site_relative ${python_prefix} ${Python3_SITEARCH})
if(python_site_relative MATCHES "^\\.\\.")
  set(python_site_relative lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(FOOTHOLD_PYTHON_INSTALL_DIR ${python_site_relative} CACHE STRING
    "Where `cmake --install` puts the foothold Python package, relative to the prefix")
install(TARGETS foothold_python LIBRARY DESTINATION ${FOOTHOLD_PYTHON_INSTALL_DIR}/foothold
        COMPONENT python)
install(FILES ${python_sources} DESTINATION ${FOOTHOLD_PYTHON_INSTALL_DIR}/foothold
        COMPONENT python)

if(FOOTHOLD_BUILD_TESTS)
  # One ctest test per test file; the pytest cache and byte code stay out of
  # the source tree.
  set(python_env
    PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
    PYTHONDONTWRITEBYTECODE=1
    MPLBACKEND=Agg
    FOOTHOLD_CLI=$<TARGET_FILE:foothold>
    FOOTHOLD_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    FOOTHOLD_BUILD_DIR=${PROJECT_BINARY_DIR}
    FOOTHOLD_PYTHON_INSTALL_DIR=${FOOTHOLD_PYTHON_INSTALL_DIR})
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test ${python_tests})
    get_filename_component(name ${test} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME Python.${name}
      COMMAND ${CMAKE_COMMAND} -E env ${python_env}
              ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
    set_tests_properties(Python.${name} PROPERTIES LABELS python TIMEOUT 600)
  endforeach()
endif()
