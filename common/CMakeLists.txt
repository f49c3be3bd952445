# The smart object model and everything that needs no GUI. No Qt.
add_library(somod_common
  src/availability.cpp
  src/catalog.cpp
  src/diagnostic.cpp
  src/names.cpp
  src/nametable.cpp
  src/numbers.cpp
  src/planblocks.cpp
  src/references.cpp
  src/resourcefolder.cpp
  src/sha256.cpp
  src/smartobject.cpp
  src/transform.cpp
  src/utf8.cpp
  src/validation/callgraph.cpp
  src/validation/featurechecks.cpp
  src/validation/planchecks.cpp
  src/validation/unused.cpp
  src/validation/validator.cpp
  src/mesh/baselines.cpp
  src/mesh/indexedfaceset.cpp
  src/mesh/meshdiagnostics.cpp
  src/mesh/meshstats.cpp
  src/mesh/primitives.cpp
  src/mesh/startopology.cpp
  src/mesh/starvertex.cpp
)
add_library(somod::common ALIAS somod_common)
# The version, written from the project() call: somod/common/version.h.
configure_file(version/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/somod/common/version.h @ONLY)
target_include_directories(somod_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
target_link_libraries(somod_common PUBLIC Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:somod_options> $<BUILD_INTERFACE:somod_coverage>)

# Where the data is: share/somod relative to bin/, and the configured prefix's (resourcefolder.h).
file(RELATIVE_PATH data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/somod)
set_source_files_properties(src/resourcefolder.cpp PROPERTIES COMPILE_DEFINITIONS
  "SOMOD_DATA_FROM_BIN=\"${data_from_bin}\";SOMOD_INSTALLED_DATA=\"${CMAKE_INSTALL_FULL_DATADIR}/somod\"")

somod_install_library(somod_common common somodTargets)
somod_install_headers()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/somod/common/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/somod/common)
