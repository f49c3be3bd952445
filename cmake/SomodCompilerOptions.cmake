# Warnings, sanitizers and the compiler launcher, applied to every somod target
# through the somod_options interface library.
add_library(somod_options INTERFACE)
add_library(somod::options ALIAS somod_options)

target_compile_options(somod_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wconversion -Wsign-conversion
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  # C++20 designated initializers name only the members they set.
  -Wno-missing-field-initializers)
if(SOMOD_WARNINGS_AS_ERRORS)
  target_compile_options(somod_options INTERFACE -Werror)
endif()

if(SOMOD_SANITIZE OR SOMOD_FUZZ)  # the fuzz targets run sanitized too
  target_compile_options(somod_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(somod_options INTERFACE -fsanitize=address,undefined)
endif()

find_program(SOMOD_CCACHE ccache)
if(SOMOD_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SOMOD_CCACHE}" CACHE STRING "" FORCE)
endif()

# What libFuzzer's coverage needs: the libraries the fuzz targets feed, and the targets, are
# instrumented (somod_coverage, which they link); the unit tests are not, which makes them an
# eighth faster to compile in the sanitizer build. The fuzz targets add the driver.
add_library(somod_coverage INTERFACE)
if(SOMOD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOMOD_FUZZ needs clang (the fuzz preset sets CMAKE_CXX_COMPILER=clang++)")
  endif()
  target_compile_options(somod_coverage INTERFACE -fsanitize=fuzzer-no-link)
endif()
