# sotool run as a user runs it: its command line, `sotool play` on the scenarios, `mesh-stats`.
somod_test(sotool_tests unit
  sotool_test.cpp
  play_test.cpp
  meshstats_test.cpp
  trust_test.cpp
  LIBS somod::formats nlohmann_json::nlohmann_json)
target_compile_definitions(sotool_tests PRIVATE SOTOOL_PATH="$<TARGET_FILE:sotool>")
add_dependencies(sotool_tests sotool)
