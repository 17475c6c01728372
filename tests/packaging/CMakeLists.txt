# Installing foothold and building a user's program against the installed
# tree, with find_package and with pkg-config (docs/installing.md). Not under
# the sanitizers: the installed libraries carry no sanitizer flags, so a
# plain consumer could not link the instrumented objects.
if(NOT FOOTHOLD_SANITIZE)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/installed)
  set(script ${CMAKE_CURRENT_SOURCE_DIR}/check-install)
  add_test(NAME Packaging.InstallsIntoAPrefix COMMAND ${script} install ${PROJECT_BINARY_DIR} ${work})
  add_test(NAME Packaging.FindPackageConsumerBuildsAndRuns
           COMMAND ${script} cmake ${PROJECT_SOURCE_DIR} ${work})
  add_test(NAME Packaging.PkgConfigConsumerBuildsAndRuns
           COMMAND ${script} pkg-config ${PROJECT_SOURCE_DIR} ${work})
  add_test(NAME Packaging.CoreOnlyBuildsWithoutTheSimulator
           COMMAND ${script} core-only ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/core-only)
  set_tests_properties(Packaging.CoreOnlyBuildsWithoutTheSimulator PROPERTIES
                       TIMEOUT 2400 PROCESSORS 2 LABELS packaging)
  set_tests_properties(Packaging.InstallsIntoAPrefix PROPERTIES FIXTURES_SETUP foothold_installed
                       LABELS packaging)
  set_tests_properties(Packaging.FindPackageConsumerBuildsAndRuns
                       Packaging.PkgConfigConsumerBuildsAndRuns
                       PROPERTIES FIXTURES_REQUIRED foothold_installed LABELS packaging)
endif()
