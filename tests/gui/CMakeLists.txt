# GUI tests: QTest drives the real widgets, under Xvfb when it is there (CTest label "gui").
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)
find_program(SOMOD_XVFB_RUN xvfb-run)

# somod_gui_test(NAME SOURCES...): one QTest program, run under xvfb-run.
function(somod_gui_test name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE somod_editor Qt6::Test somod::options)
  target_compile_definitions(${name} PRIVATE
    SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOMOD_SCREENSHOTS="${CMAKE_BINARY_DIR}/screenshots"
    SOMOD_CRASHER="$<TARGET_FILE:gui_crasher>")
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
somod_gui_test(buildautodoor_test buildautodoor_test.cpp designer.cpp)
somod_gui_test(undoredo_test undoredo_test.cpp designer.cpp)
somod_gui_test(screenshots_test screenshots_test.cpp designer.cpp)
