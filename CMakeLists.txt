cmake_minimum_required(VERSION 3.25)
project(somod VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Smart objects: modeler, formats and runtime")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SOMOD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SOMOD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SOMOD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SOMOD_BENCHMARKS "Build the benchmark programs" ON)
option(BUILD_TESTING "Build the tests" ON)
option(SOMOD_BUILD_GUI "Build the Qt programs (the somod modeler)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SomodCompilerOptions)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)

add_subdirectory(common)
add_subdirectory(formats)
add_subdirectory(runtime)
if(SOMOD_BUILD_GUI)
  add_subdirectory(modeler)
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SOMOD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
