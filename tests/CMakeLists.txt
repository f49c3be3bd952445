find_package(GTest REQUIRED)
include(GoogleTest)

# Tests find the repository's files (templates, fixtures, assets) through these paths.
add_library(somod_test_support INTERFACE)
target_include_directories(somod_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(somod_test_support INTERFACE
  SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(somod_test_support INTERFACE GTest::gtest GTest::gtest_main somod::options)

# somod_test(NAME LABEL SOURCES... [LIBS ...]): one GoogleTest program, its tests labelled.
function(somod_test name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE somod_test_support ${ARG_LIBS})
  # Listed when the tests run, so that a new fixture is a new test without a rebuild.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                       DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES)
endfunction()

somod_test(common_tests unit
  common/availability_test.cpp
  common/catalog_test.cpp
  common/nametable_test.cpp
  common/numbers_test.cpp
  common/planblocks_test.cpp
  common/references_test.cpp
  common/sha256_test.cpp
  common/subject_test.cpp
  common/validator_test.cpp
  LIBS somod::formats)

somod_test(formats_tests unit
  formats/legacyreader_test.cpp
  formats/legacywriter_test.cpp
  formats/roundtrip_test.cpp
  formats/fileio_test.cpp
  formats/robustness_test.cpp
  formats/malformed_test.cpp
  formats/jsonformat_test.cpp
  LIBS somod::formats)

# The runtime's scenario suite (tests/scenarios).
somod_test(runtime_tests unit
  runtime/scenario_test.cpp
  LIBS somod::runtime nlohmann_json::nlohmann_json)

if(SOMOD_BUILD_SOTOOL)
  add_subdirectory(sotool)
  add_subdirectory(python)
endif()
if(SOMOD_BUILD_GUI)
  add_subdirectory(gui)
endif()

if(SOMOD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The golden JSON files follow the published schema (Debian's python3-jsonschema).
find_program(SOMOD_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SOMOD_SYSTEM_PYTHON)
  file(GLOB SOMOD_GOLDEN_JSON ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.json)
  add_test(NAME JsonSchema.GoldenFilesFollowTheSchema
           COMMAND ${SOMOD_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_schema.py
                   ${PROJECT_SOURCE_DIR}/resources/schema/somod-1.schema.json ${SOMOD_GOLDEN_JSON})
  set_tests_properties(JsonSchema.GoldenFilesFollowTheSchema PROPERTIES LABELS unit)
endif()

# The runtime's instructions, scheduler, animation and users, one point at a time.
somod_test(runtime_unit_tests unit
  runtime/agworld_test.cpp
  runtime/truststore_test.cpp
  runtime/directinteraction_test.cpp
  runtime/interpreter_test.cpp
  runtime/motion_test.cpp
  runtime/reach_test.cpp
  LIBS somod::runtime)

# The star-vertex mesh of thesis chapter 3: table 3.1, the travel operators, building and its diagnostics.
somod_test(mesh_tests unit
  mesh/builder_test.cpp
  mesh/faces_test.cpp
  mesh/layouts_test.cpp
  mesh/table31_test.cpp
  mesh/travel_test.cpp
  LIBS somod::common)

# The test actor (issue 4): BVH reader, joint mapping and skeleton, resources, walking, the articulated actor.
somod_test(actor_tests unit
  actor/approach_test.cpp
  actor/body_test.cpp
  actor/bvh_test.cpp
  actor/gesture_test.cpp
  actor/keyframe_test.cpp
  actor/resources_test.cpp
  actor/scenarios_test.cpp
  actor/sit_test.cpp
  actor/takeput_test.cpp
  actor/walk_test.cpp
  LIBS somod::runtime nlohmann_json::nlohmann_json)

# Geometry import (issue 6): Assimp and Coin files written here and made by others, the library's
# cache and placeholders, malformed files, and the templates' own part files.
somod_test(geometry_tests unit
  geometry/import_test.cpp
  geometry/inventor_test.cpp
  geometry/library_test.cpp
  geometry/malformed_test.cpp
  geometry/templates_test.cpp
  geometry/sanitizer_suppressions.cpp
  LIBS somod::geometry)
find_package(assimp REQUIRED)  # the FBX test writes its file with Assimp's exporter
target_link_libraries(geometry_tests PRIVATE assimp::assimp)
# The committed template geometry is what templates/tools/make_geometry.py writes.
find_program(SOMOD_GEOMETRY_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SOMOD_GEOMETRY_PYTHON)
  add_test(NAME TemplateGeometry.GeneratorWritesTheCommittedFiles
           COMMAND ${SOMOD_GEOMETRY_PYTHON} ${PROJECT_SOURCE_DIR}/templates/tools/make_geometry.py --check)
  set_tests_properties(TemplateGeometry.GeneratorWritesTheCommittedFiles PROPERTIES LABELS unit)
endif()

# The articulated actor's skeleton, IK solver and push action (issue 4; docs/ik.md).
somod_test(actor_ik_tests unit
  actor/ik_skeleton_test.cpp
  actor/ik_solver_test.cpp
  actor/ik_tracking_test.cpp
  actor/pushaction_test.cpp
  LIBS somod::runtime somod::formats)

# The installed package: a program of another project builds against it and runs (issue 12).
add_subdirectory(install)

# The natural-language shell (issue 16): AgDialog on the templates.
somod_test(agdialog_tests unit
  runtime/agdialog_test.cpp
  LIBS somod::runtime)
