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
target_include_directories(somod_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(somod_formats PUBLIC somod::common PRIVATE nlohmann_json::nlohmann_json somod::options)
