# Readers and writers of smart objects. No Qt.
add_library(somod_formats
  src/fileio.cpp
  src/format.cpp
  src/registry.cpp
  src/json/jsonformat.cpp
  src/json/jsonparser.cpp
  src/json/jsonplan.cpp
  src/json/jsonreader.cpp
  src/json/jsonrecord.cpp
  src/json/jsonsyntax.cpp
  src/json/jsontext.cpp
  src/json/jsonwriter.cpp
  src/legacy/legacyfeatures.cpp
  src/legacy/legacyformat.cpp
  src/legacy/legacylexer.cpp
  src/legacy/legacyplans.cpp
  src/legacy/legacyreader.cpp
  src/legacy/legacywriter.cpp
)
add_library(somod::formats ALIAS somod_formats)
target_include_directories(somod_formats PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(somod_formats PUBLIC somod::common
                      PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:somod_options> $<BUILD_INTERFACE:somod_coverage>)

# Geometry of parts (issue 6): Assimp for the common formats, Coin3D for Open Inventor. A library
# of its own, so that what links somod::formats alone (a simulator) needs no Coin. No Qt.
find_package(assimp REQUIRED)
find_package(Coin REQUIRED)
add_library(somod_geometry
  src/geometry/assimpreader.cpp
  src/geometry/coinreader.cpp
  src/geometry/geometrylibrary.cpp
  src/geometry/geometryunits.cpp
  src/geometry/meshconversion.cpp
)
add_library(somod::geometry ALIAS somod_geometry)
target_include_directories(somod_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(somod_geometry PUBLIC somod::formats
                      PRIVATE assimp::assimp Coin::Coin $<BUILD_INTERFACE:somod_options> $<BUILD_INTERFACE:somod_coverage>)

# BVH motion capture (the test actor's walk, issue 4) through Assimp's BVH importer, checked
# first by our own reader for positioned diagnostics.
find_package(assimp CONFIG REQUIRED)
target_sources(somod_formats PRIVATE src/bvh.cpp src/bvhcheck.cpp)
target_link_libraries(somod_formats PRIVATE assimp::assimp)

somod_install_library(somod_formats formats somodTargets)
somod_install_library(somod_geometry geometry somodGeometryTargets)
somod_install_headers()
