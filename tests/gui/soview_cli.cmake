# soview's headless command line (docs/soview.md), run by CTest:
#   MODE=same   : soview SCENARIO --frames N --final-state A and `sotool play SCENARIO` > B give
#                 the same bytes, and the screenshot is written;
#   MODE=bad    : soview on a bad SCENARIO exits 1 and prints EXPECT on stderr;
#   MODE=script : soview --script SCRIPT --frames 400 --screenshot exits STATUS, writes the
#                 screenshot, and prints EXPECT (on stdout or stderr).
# Under Xvfb when it is there (XVFB_RUN), with a screen large enough for the window.
set(soview ${SOVIEW})
if(XVFB_RUN)
  set(soview ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" ${SOVIEW})
endif()
if(MODE STREQUAL "same")
  file(MAKE_DIRECTORY ${OUT})
  execute_process(COMMAND ${soview} ${SCENARIO} --frames 100000 --screenshot ${OUT}/soview-cli.png
                          --final-state ${OUT}/soview-cli.json
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "soview exited ${rc}: ${err}")
  endif()
  execute_process(COMMAND ${SOTOOL} play ${SCENARIO} OUTPUT_FILE ${OUT}/sotool-cli.json RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sotool play exited ${rc}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/soview-cli.json ${OUT}/sotool-cli.json
                  RESULT_VARIABLE differ)
  if(differ)
    file(READ ${OUT}/soview-cli.json a)
    file(READ ${OUT}/sotool-cli.json b)
    message(FATAL_ERROR "soview's final state differs from sotool play's:\n${a}\n${b}")
  endif()
  if(NOT EXISTS ${OUT}/soview-cli.png)
    message(FATAL_ERROR "no screenshot")
  endif()
elseif(MODE STREQUAL "bad")
  execute_process(COMMAND ${soview} ${SCENARIO} --frames 10 RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "soview exited ${rc}, not 1: ${err}")
  endif()
  string(FIND "${err}" "${EXPECT}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "soview's stderr does not say '${EXPECT}':\n${err}")
  endif()
elseif(MODE STREQUAL "script")
  file(MAKE_DIRECTORY ${OUT})
  execute_process(COMMAND ${soview} --script ${SCRIPT} --frames 400 --screenshot ${OUT}/soview-cli-script.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL STATUS)
    message(FATAL_ERROR "soview exited ${rc}, not ${STATUS}: ${out}${err}")
  endif()
  string(FIND "${out}${err}" "${EXPECT}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "soview does not say '${EXPECT}':\n${out}${err}")
  endif()
  if(NOT EXISTS ${OUT}/soview-cli-script.png)
    message(FATAL_ERROR "no screenshot")
  endif()
endif()
