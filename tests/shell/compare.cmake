# One case of sotool shell (tests/shell): CASE.in on standard input, the arguments of CASE.args,
# standard output equal to CASE.expected byte for byte, and the exit status of CASE.exit (0
# without one). cmake -DSOTOOL=... -DCASE=... -DACTUAL=FILE -P compare.cmake, run in this folder;
# a different output is written to ACTUAL.
file(READ ${CASE}.args arguments)
string(STRIP "${arguments}" arguments)
set(shown "${arguments}")
separate_arguments(arguments UNIX_COMMAND "${arguments}")
set(expected_exit 0)
if(EXISTS ${CASE}.exit)
  file(READ ${CASE}.exit expected_exit)
  string(STRIP "${expected_exit}" expected_exit)
endif()
execute_process(COMMAND ${SOTOOL} shell ${arguments}
                INPUT_FILE ${CASE}.in OUTPUT_VARIABLE output ERROR_VARIABLE errors RESULT_VARIABLE status)
file(READ ${CASE}.expected expected)
if(NOT output STREQUAL expected)
  file(WRITE ${ACTUAL} "${output}")
  message(FATAL_ERROR "sotool shell ${shown} < ${CASE}.in: the output differs from ${CASE}.expected "
                      "(it is in ${ACTUAL})\n--- output:\n${output}\n--- errors:\n${errors}")
endif()
if(NOT status STREQUAL expected_exit)
  message(FATAL_ERROR "sotool shell ${shown} < ${CASE}.in: exit ${status}, not ${expected_exit}\n${errors}")
endif()
