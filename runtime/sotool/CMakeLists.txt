# sotool: the command line of SPEC.md section 7. It links no Qt.
add_executable(sotool
  main.cpp
  cli.cpp
  commandconvert.cpp
  commandinfo.cpp
  commandinteractions.cpp
  commandmeshstats.cpp
  commandplay.cpp
  commandvalidate.cpp
)
target_link_libraries(sotool PRIVATE somod::runtime nlohmann_json::nlohmann_json somod::options)
# mesh-stats reads geometry with Assimp (Debian's libassimp-dev); only sotool links it.
find_package(assimp REQUIRED)
target_link_libraries(sotool PRIVATE assimp::assimp)
install(TARGETS sotool)
