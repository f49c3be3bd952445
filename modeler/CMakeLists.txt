# somod, the Qt 6 Widgets modeler. Its editor code is a library that the GUI tests link.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)

add_library(somod_editor STATIC
  editor/descriptioneditor.cpp
  editor/diagnosticspanel.cpp
  editor/document.cpp
  editor/edits.cpp
  editor/editors/behavioreditor.cpp
  editor/editors/behavioreditoredits.cpp
  editor/editors/actioneditor.cpp
  editor/editors/commandeditor.cpp
  editor/editors/editorfactory.cpp
  editor/editors/editorwidgets.cpp
  editor/editors/featureeditor.cpp
  editor/editors/gestureeditor.cpp
  editor/editors/matrixeditor.cpp
  editor/editors/parteditor.cpp
  editor/editors/positioneditor.cpp
  editor/editors/statemachineeditor.cpp
  editor/editors/variableeditor.cpp
  editor/editors/helppane.cpp
  editor/editors/instructionform.cpp
  editor/editors/planedits.cpp
  editor/editors/planmodel.cpp
  editor/featurelistmodel.cpp
  editor/planmonitor.cpp
  editor/preview/previewpanel.cpp
  editor/preview/previewtimeline.cpp
  editor/preview/previewtimelinedrawing.cpp
  editor/preview/previewrecord.cpp
  editor/preview/previewsession.cpp
  editor/mainwindow.cpp
  editor/recovery.cpp
  editor/undocommands.cpp
)
set_target_properties(somod_editor PROPERTIES AUTOMOC ON)
target_include_directories(somod_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/editor ${CMAKE_CURRENT_SOURCE_DIR}/editor/preview)
target_link_libraries(somod_editor PUBLIC somod::formats Qt6::Widgets PRIVATE Eigen3::Eigen somod::options)

# The 3D view (modeler/view, docs/view.md): Qt3D in the main window, drawn with the drawing library
# somod shares with soview (runtime/view).
target_sources(somod_editor PRIVATE
  view/actordrag.cpp
  view/manipulator.cpp
  view/objectview.cpp
  view/objectviewedits.cpp
)
target_include_directories(somod_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/view)
target_link_libraries(somod_editor PUBLIC somod::view)

add_executable(somod app/main.cpp)
set_target_properties(somod PROPERTIES AUTOMOC ON)
target_link_libraries(somod PRIVATE somod_editor somod::options)

# somod as a desktop application (docs/modeler.md): its icon, drawn in resources/icons/somod.svg
# and rendered to PNGs by resources/icons/make_icons.py, compiled in as :/icons for the window and
# the About box (Qt reads no SVG without its SVG plugin); installed with the .desktop file and the
# MIME types of smart object files (resources/mime/somod.xml).
set(SOMOD_ICONS_DIR ${PROJECT_SOURCE_DIR}/resources/icons)
include(GNUInstallDirs)
set(somod_icon_files)
foreach(size 16 32 48 64 128 256)
  list(APPEND somod_icon_files ${SOMOD_ICONS_DIR}/somod-${size}.png)
  install(FILES ${SOMOD_ICONS_DIR}/somod-${size}.png RENAME somod.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${SOMOD_ICONS_DIR}/somod.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
qt_add_resources(somod_editor somod_icons PREFIX /icons BASE ${SOMOD_ICONS_DIR} FILES ${somod_icon_files})

install(TARGETS somod)
install(FILES somod.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/mime/somod.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
