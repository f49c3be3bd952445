# GUI tests: QTest drives the real widgets, under Xvfb when it is there (CTest label "gui").
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)
find_program(SOMOD_XVFB_RUN xvfb-run)

# What every GUI test file builds with: the modeler, QTest, and where things are (guitest.h).
add_library(somod_gui_test_support INTERFACE)
target_include_directories(somod_gui_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(somod_gui_test_support INTERFACE somod_editor Qt6::Test somod::options)
target_compile_definitions(somod_gui_test_support INTERFACE
  SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SOMOD_SCREENSHOTS="${CMAKE_BINARY_DIR}/screenshots"
  SOMOD_CRASHER="$<TARGET_FILE:gui_crasher>")

# somod_gui_test(NAME SOURCES...): one QTest program, run under xvfb-run.
function(somod_gui_test name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE somod_gui_test_support)
  if(SOMOD_XVFB_RUN)
    add_test(NAME gui.${name} COMMAND ${SOMOD_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
    set(platform "QT_QPA_PLATFORM=xcb")
  else()
    add_test(NAME gui.${name} COMMAND ${name})
    set(platform "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT 300
                       ENVIRONMENT "${platform};XDG_RUNTIME_DIR=/tmp/somod-xdg-runtime;QT_LOGGING_RULES=qt.qpa.*=false")
  add_dependencies(${name} gui_crasher)
endfunction()

# Makes edits and dies without cleaning up, for the recovery test.
add_executable(gui_crasher crasher.cpp)
set_target_properties(gui_crasher PROPERTIES AUTOMOC ON)
target_link_libraries(gui_crasher PRIVATE somod_editor somod::options)

somod_gui_test(mainwindow_test mainwindow_test.cpp)

# The 3D view (modeler/view): templates drawn, picking, highlighting, manipulators, references.
find_package(Qt6 6.4 REQUIRED COMPONENTS 3DCore 3DRender 3DExtras)
somod_gui_test(view_test view_test.cpp)
# It checks the view against the runtime: a child part drawn where a simulation puts it.
target_link_libraries(view_test PRIVATE somod::runtime)
# The designer the next three drive the modeler with (designer.h), compiled once for them.
add_library(somod_gui_designer STATIC designer.cpp)
set_target_properties(somod_gui_designer PROPERTIES AUTOMOC ON)
target_link_libraries(somod_gui_designer PUBLIC somod_gui_test_support)
foreach(test buildautodoor_test undoredo_test screenshots_test)
  somod_gui_test(${test} ${test}.cpp)
  target_link_libraries(${test} PRIVATE somod_gui_designer)
endforeach()

# somod as a desktop application (docs/modeler.md): the MIME types in a database made by
# update-mime-database, the icon, the About box.
somod_gui_test(desktop_test desktop_test.cpp)
# The .desktop file is valid (Debian's desktop-file-utils); a warning fails it too.
find_program(SOMOD_DESKTOP_FILE_VALIDATE desktop-file-validate)
if(SOMOD_DESKTOP_FILE_VALIDATE)
  add_test(NAME Desktop.TheDesktopFileIsValid
           COMMAND ${SOMOD_DESKTOP_FILE_VALIDATE} ${PROJECT_SOURCE_DIR}/modeler/somod.desktop)
  set_tests_properties(Desktop.TheDesktopFileIsValid PROPERTIES LABELS unit FAIL_REGULAR_EXPRESSION "error:|warning:")
endif()
# The committed PNGs are what resources/icons/make_icons.py renders from the SVGs; skipped (77)
# where librsvg and cairo are not there to render them.
find_program(SOMOD_ICONS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SOMOD_ICONS_PYTHON)
  add_test(NAME Desktop.TheIconsAreRenderedFromTheSvg
           COMMAND ${SOMOD_ICONS_PYTHON} ${PROJECT_SOURCE_DIR}/resources/icons/make_icons.py --check)
  set_tests_properties(Desktop.TheIconsAreRenderedFromTheSvg PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
endif()

# soview, the runtime viewer (docs/soview.md): its window driven as a person would.
somod_gui_test(soview_test soview_test.cpp)
target_link_libraries(soview_test PRIVATE somod_viewer)
# Its scripts and Python console (issue 16).
somod_gui_test(soviewscript_test soviewscript_test.cpp)
target_link_libraries(soviewscript_test PRIVATE somod_viewer)
# Its headless command line: the final state byte for byte sotool play's, and bad files exit 1 with
# their diagnostics (soview_cli.cmake).
set(soview_run -DSOVIEW=$<TARGET_FILE:soview> -DXVFB_RUN=${SOMOD_XVFB_RUN})
# A scenario of each kind: gestures and take/put, a runaway plan failing beside the rest, three
# actors queueing at a door, riding a lift, sitting down.
set(soview_scenarios computer_floppy runaway_plan three_actors_through_the_door lift_up_and_back chair_sit_and_stand)
set(soview_cli_tests)
foreach(scenario ${soview_scenarios})
  add_test(NAME gui.soview.FinalStateIsSotoolPlays.${scenario}
           COMMAND ${CMAKE_COMMAND} -DMODE=same ${soview_run} -DSOTOOL=$<TARGET_FILE:sotool>
                   -DSCENARIO=${PROJECT_SOURCE_DIR}/tests/scenarios/${scenario}.json
                   -DOUT=${CMAKE_BINARY_DIR}/screenshots/soview-cli-${scenario}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/soview_cli.cmake)
  list(APPEND soview_cli_tests gui.soview.FinalStateIsSotoolPlays.${scenario})
endforeach()
add_test(NAME gui.soview.AMalformedScenarioExitsOne
         COMMAND ${CMAKE_COMMAND} -DMODE=bad ${soview_run}
                 -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_scenario.json
                 "-DEXPECT=bad_scenario.json:3:13: error: \"frames\" must be a finite number, found a string"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/soview_cli.cmake)
add_test(NAME gui.soview.AnInvalidObjectExitsOne
         COMMAND ${CMAKE_COMMAND} -DMODE=bad ${soview_run}
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/tests/invalid/01-command-unknown-part.so
                 "-DEXPECT=01-command-unknown-part.so:21:18: error: command 'open_1' names no part 'drawer2'"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/soview_cli.cmake)
# A script headless: the appendix's walk in circles, and one that raises (exit 1, its traceback).
add_test(NAME gui.soview.AScriptPlaysHeadless
         COMMAND ${CMAKE_COMMAND} -DMODE=script ${soview_run} -DSTATUS=0
                 -DSCRIPT=${PROJECT_SOURCE_DIR}/tests/python/appendix/walk_in_circles.py
                 -DOUT=${CMAKE_BINARY_DIR}/screenshots "-DEXPECT=" -P ${CMAKE_CURRENT_SOURCE_DIR}/soview_cli.cmake)
add_test(NAME gui.soview.AScriptThatRaisesExitsOne
         COMMAND ${CMAKE_COMMAND} -DMODE=script ${soview_run} -DSTATUS=1
                 -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/data/raises.py -DOUT=${CMAKE_BINARY_DIR}/screenshots/raises
                 "-DEXPECT=ValueError: vhwalk: vh 3 does not exist" -P ${CMAKE_CURRENT_SOURCE_DIR}/soview_cli.cmake)
set_tests_properties(${soview_cli_tests} gui.soview.AMalformedScenarioExitsOne gui.soview.AScriptPlaysHeadless
                     gui.soview.AScriptThatRaisesExitsOne gui.soview.AnInvalidObjectExitsOne PROPERTIES LABELS gui TIMEOUT 300
                     ENVIRONMENT "XDG_RUNTIME_DIR=/tmp/somod-xdg-runtime;QT_LOGGING_RULES=qt.qpa.*=false")

# somod's preview with test actors (issue 15, first part).
somod_gui_test(preview_test preview_test.cpp)
# Its live monitor in the main window: breakpoints, the threads' arrows, the runtime's reports.
somod_gui_test(previewmonitor_test previewmonitor_test.cpp)
# The preview's test actors dragged on the floor in the view (issue 15).
somod_gui_test(actordrag_test actordrag_test.cpp)
# Its timeline: requests, slots, variables, commands and events against the frames.
somod_gui_test(timeline_test timeline_test.cpp)
