# The drawing library (docs/view.md): a smart object's parts, positions and gestures, and the
# runtime's actors, in Qt3D, with the window they are drawn in. somod's 3D view and soview both
# draw with it; the runtime library below it stays free of Qt.
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui 3DCore 3DRender 3DExtras)
add_library(somod_view STATIC
  actorfigure.cpp
  cameradrag.cpp
  handclues.cpp
  objectscene.cpp
  orbitcamera.cpp
  partgeometry.cpp
  picking.cpp
  qt3dmeshes.cpp
  rendermesh.cpp
  scenedrawing.cpp
  shading.cpp
  shapes.cpp
  viewmath.cpp
  viewwindow.cpp
)
add_library(somod::view ALIAS somod_view)
target_include_directories(somod_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(somod_view PUBLIC somod::runtime Qt6::Gui Qt6::3DCore Qt6::3DRender Qt6::3DExtras
                      PRIVATE Eigen3::Eigen somod::options)
target_link_libraries(somod_view PRIVATE somod::geometry)
target_compile_definitions(somod_view PRIVATE SOMOD_VIEW_HAS_GEOMETRY)
