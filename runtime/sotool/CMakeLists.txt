# sotool: the command line of SPEC.md section 7. It links no Qt.
add_executable(sotool
  main.cpp
  callerrors.cpp
  cli.cpp
  commandconvert.cpp
  commandhelp.cpp
  commandinfo.cpp
  commandinteractions.cpp
  commandmeshstats.cpp
  commandplay.cpp
  commandscript.cpp
  commandshell.cpp
  commandvalidate.cpp
  embeddedpython.cpp
  helpformat.cpp
  trustedpython.cpp
)
target_link_libraries(sotool PRIVATE somod::runtime nlohmann_json::nlohmann_json somod::options)
# The command line's parsing and help: CLI11, header only (Debian's libcli11-dev).
find_package(CLI11 CONFIG REQUIRED)
target_link_libraries(sotool PRIVATE CLI11::CLI11)
# script and shell run Python with aglib built in (runtime/python).
target_link_libraries(sotool PRIVATE somod_aglib pybind11::embed)
# mesh-stats reads a geometry file as the parts' geometry is read: through the geometry library.
target_link_libraries(sotool PRIVATE somod::geometry)
install(TARGETS sotool)
