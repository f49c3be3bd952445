# sotool run as a user runs it: its command line, `sotool play` on the scenarios, `mesh-stats`.
somod_test(sotool_tests unit
  sotool_test.cpp
  play_test.cpp
  meshstats_test.cpp
  trust_test.cpp
  LIBS somod::formats nlohmann_json::nlohmann_json)
target_compile_definitions(sotool_tests PRIVATE SOTOOL_PATH="$<TARGET_FILE:sotool>")
add_dependencies(sotool_tests sotool)

# sotool shell (issue 16): scripted standard input, standard output compared byte for byte
# (tests/shell: CASE.in, CASE.args, CASE.expected, CASE.exit).
file(GLOB SOMOD_SHELL_CASES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/shell/*.in)
foreach(input ${SOMOD_SHELL_CASES})
  get_filename_component(case ${input} NAME_WE)
  add_test(NAME SotoolShell.${case}
           COMMAND ${CMAKE_COMMAND} -DSOTOOL=$<TARGET_FILE:sotool> -DCASE=${case}
                   -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/shell-${case}.actual -P compare.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/shell)
  set_tests_properties(SotoolShell.${case} PROPERTIES LABELS unit)
endforeach()
