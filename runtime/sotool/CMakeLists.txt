# sotool: the command line of SPEC.md section 7. It links no Qt.
add_executable(sotool
  main.cpp
  cli.cpp
  commandconvert.cpp
  commandinfo.cpp
  commandinteractions.cpp
  commandplay.cpp
  commandvalidate.cpp
)
target_link_libraries(sotool PRIVATE somod::runtime nlohmann_json::nlohmann_json somod::options)
install(TARGETS sotool)
