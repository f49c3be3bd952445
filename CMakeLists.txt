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
option(SOMOD_BUILD_SOTOOL "Build sotool and its tests" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(SomodCompilerOptions)
include(SomodInstall)

# The build tree is laid out as an install is: programs in bin/, data in share/somod/, so that
# a program finds its data the same way in both (common/resourcefolder.h).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
somod_stage_data(${PROJECT_SOURCE_DIR}/resources "" EXCLUDE icons mime)  # those two go to share/icons, share/mime
somod_stage_data(${PROJECT_SOURCE_DIR}/templates templates EXCLUDE tools)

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

somod_install_package()
