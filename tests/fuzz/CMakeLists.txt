# libFuzzer targets for the readers (configure with the fuzz preset). Each runs the whole
# pipeline on what the reader accepts: validation, writing, and reading back.
foreach(target fuzz_legacy_reader fuzz_json_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE somod::formats somod::options somod_coverage)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The star-vertex builder (common/mesh) on any face list: built meshes keep the operator identities.
add_executable(fuzz_mesh_builder fuzz_mesh_builder.cpp)
target_link_libraries(fuzz_mesh_builder PRIVATE somod::common somod::options somod_coverage)
target_link_options(fuzz_mesh_builder PRIVATE -fsanitize=fuzzer)

# The scenario reader of sotool play (runtime), and playing what it reads for a few frames.
add_executable(fuzz_scenario_reader fuzz_scenario_reader.cpp)
target_link_libraries(fuzz_scenario_reader PRIVATE somod::runtime somod::options somod_coverage)
target_compile_definitions(fuzz_scenario_reader PRIVATE SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(fuzz_scenario_reader PRIVATE -fsanitize=fuzzer)

# The BVH reader (the test actor's motion, issue 4): the text checker, then Assimp's importer.
add_executable(fuzz_bvh_reader fuzz_bvh_reader.cpp)
target_link_libraries(fuzz_bvh_reader PRIVATE somod::formats somod::options somod_coverage)
target_link_options(fuzz_bvh_reader PRIVATE -fsanitize=fuzzer)

# Geometry import (issue 6): Assimp's text readers (OBJ, OFF, PLY, STL), Coin's Inventor reader,
# our checks, and the conversion through the star-vertex mesh to render buffers.
add_executable(fuzz_geometry fuzz_geometry.cpp)
target_link_libraries(fuzz_geometry PRIVATE somod::geometry somod::options somod_coverage)
target_link_options(fuzz_geometry PRIVATE -fsanitize=fuzzer)

# The actor's data files (issue 4): the joint mapping (built into a body from the real walk),
# hand shapes and action descriptions.
add_executable(fuzz_actor_files fuzz_actor_files.cpp)
target_link_libraries(fuzz_actor_files PRIVATE somod::runtime somod::options somod_coverage)
target_link_options(fuzz_actor_files PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_actor_files PRIVATE SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
