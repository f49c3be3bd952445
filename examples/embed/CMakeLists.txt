# A simulator of another project that embeds somod's runtime: it builds against an installed
# somod only (find_package), never against somod's source tree. See README.md beside this file.
cmake_minimum_required(VERSION 3.25)
project(embed LANGUAGES CXX)

find_package(somod 0.1 CONFIG REQUIRED)

add_executable(embed main.cpp)
target_compile_features(embed PRIVATE cxx_std_20)
target_link_libraries(embed PRIVATE somod::runtime)
# The automatic door of the installed templates, unless the command line names another object.
target_compile_definitions(embed PRIVATE SOMOD_DATA_DIR="${somod_DATA_DIR}")
