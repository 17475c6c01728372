cmake_minimum_required(VERSION 3.25)
# cmake -DLINKS=FILE -DFORBIDDEN="a;b" -P forbidden_links.cmake
# Fails when FILE (one linked target or library per line) names any of FORBIDDEN.
file(STRINGS ${LINKS} links)
set(found "")
foreach(name ${FORBIDDEN})
  if(name IN_LIST links)
    list(APPEND found ${name})
  endif()
endforeach()
if(found)
  # NOTICE prints the line as it is; FATAL_ERROR would wrap a long path, and
  # the self-test looks for the whole line.
  message(NOTICE "${LINKS}: links ${found}")
  message(FATAL_ERROR "forbidden links")
endif()
list(LENGTH links count)
message(STATUS "${LINKS}: ${count} targets and libraries, none of ${FORBIDDEN}")
