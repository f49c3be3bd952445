# aglib (issue 16, docs/aglib.md): the Python binding over AgWorld. The functions are one library
# (somod_aglib) that the extension module for plain python3 and sotool (sotool script) both link.
#
# Debian's Python, not one a version manager puts first on PATH: the module is built for the
# python3 that reads lib/python3/dist-packages, and sotool embeds that one.
find_program(SOMOD_PYTHON_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(Python_EXECUTABLE ${SOMOD_PYTHON_EXECUTABLE})
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed GLOBAL)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED GLOBAL)  # Debian's pybind11-dev; sotool links it too

add_library(somod_aglib STATIC aglib.cpp pythonfunc.cpp)
target_include_directories(somod_aglib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(somod_aglib PUBLIC somod::runtime pybind11::headers Python::Module
                      PRIVATE somod::options)
# In the extension module (a shared library) and in sotool alike; hidden, as pybind11 asks.
set_target_properties(somod_aglib PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)

# The extension module, in lib/python3/dist-packages (SOMOD_PYTHON_DIR) of the build tree and of
# the install, where it finds the data in share/somod of the same prefix.
pybind11_add_module(aglib MODULE NO_EXTRAS aglibmodule.cpp)
target_link_libraries(aglib PRIVATE somod_aglib somod::options)
file(RELATIVE_PATH data_from_python /prefix/${SOMOD_PYTHON_DIR} /prefix/${SOMOD_DATA_DIR})
target_compile_definitions(aglib PRIVATE SOMOD_DATA_FROM_PYTHON="${data_from_python}")
# The static libraries' symbols stay inside the module.
target_link_options(aglib PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(aglib PROPERTIES CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${SOMOD_PYTHON_DIR})
install(TARGETS aglib LIBRARY DESTINATION ${SOMOD_PYTHON_DIR})
