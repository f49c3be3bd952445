# The smart object model and everything that needs no GUI. No Qt.
add_library(somod_common
  src/availability.cpp
  src/catalog.cpp
  src/diagnostic.cpp
  src/names.cpp
  src/nametable.cpp
  src/numbers.cpp
  src/references.cpp
  src/smartobject.cpp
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
target_include_directories(somod_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(somod_common PUBLIC Eigen3::Eigen PRIVATE somod::options)
