# Benchmark programs (SPEC.md section 8): each measures somod side by side with a named peer
# in one run and prints the ratios; --quick runs in under a minute.
find_package(benchmark REQUIRED)

add_library(somod_bench_support STATIC benchreport.cpp floors.cpp generate.cpp interleaved.cpp)
target_include_directories(somod_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(somod_bench_support PUBLIC somod::formats benchmark::benchmark
                      PRIVATE nlohmann_json::nlohmann_json somod::options)

# The JSON peers: nlohmann::json, which formats/ uses, and simdjson (Debian's libsimdjson-dev 3.0,
# whose CMake config names simdjson::simdjson), the parser users pick for speed.
find_package(simdjson REQUIRED CONFIG)
add_executable(bench_formats bench_formats.cpp)
target_link_libraries(bench_formats PRIVATE somod_bench_support nlohmann_json::nlohmann_json simdjson::simdjson
                      somod::options)

add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE somod_bench_support somod::runtime somod::options)
target_compile_definitions(bench_runtime PRIVATE SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The star-vertex mesh against OpenMesh (Debian's libopenmesh-dev, which installs a CMake config
# with the OpenMeshCore target; its headers are system headers, so they add no warnings).
find_package(OpenMesh REQUIRED CONFIG)
add_executable(bench_starvertex bench_starvertex.cpp openmeshpeer.cpp)
target_link_libraries(bench_starvertex PRIVATE somod_bench_support OpenMeshCore somod::options)

# The IK solver and push action against KDL's Levenberg-Marquardt and joint-limited Newton-Raphson
# chain solvers (Debian's liborocos-kdl-dev; its config names the library, its headers are under
# /usr/include/kdl).
find_package(orocos_kdl REQUIRED CONFIG)
add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE somod_bench_support somod::runtime ${orocos_kdl_LIBRARIES} somod::options)

# The 3D view: opening the desk to its first frame, and frames with 100 desks (docs/view.md).
if(SOMOD_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS 3DLogic)
  add_executable(bench_view bench_view.cpp)
  target_link_libraries(bench_view PRIVATE somod_bench_support somod_editor Qt6::3DLogic somod::options)
  target_compile_definitions(bench_view PRIVATE SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The summary line every benchmark prints: what is met, what did not run, the exit code.
somod_test(benchreport_tests unit benchreport_test.cpp LIBS somod_bench_support nlohmann_json::nlohmann_json)

# soview: the lab of 90 objects and 10 actors, and opening a scenario (docs/soview.md).
if(SOMOD_BUILD_GUI)
  add_executable(bench_viewer bench_viewer.cpp)
  target_link_libraries(bench_viewer PRIVATE somod_bench_support somod_viewer Qt6::3DLogic somod::options)
  target_compile_definitions(bench_viewer PRIVATE SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# somod's preview (issue 15): re-simulating 30 s after a hot reload or a seek back, against the same
# frames played by a ScenarioPlayer. PreviewSession has no Qt, but it lives in the editor's library.
if(SOMOD_BUILD_GUI)
  add_executable(bench_preview bench_preview.cpp)
  target_link_libraries(bench_preview PRIVATE somod_bench_support somod_editor somod::runtime somod::options)
  target_compile_definitions(bench_preview PRIVATE SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# aglib (issue 16): a script of 100 actors walking and interacting for 1,000 frames, against the same
# scenario played by a ScenarioPlayer, in one process (the interpreter embedded, as sotool embeds it).
if(TARGET somod_aglib)
  add_executable(bench_aglib bench_aglib.cpp)
  target_link_libraries(bench_aglib PRIVATE somod_bench_support somod_aglib pybind11::embed somod::runtime somod::options)
  target_compile_definitions(bench_aglib PRIVATE SOMOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
