# somod installed and embedded (issue 12): `cmake --install` into a temporary prefix, then
# examples/embed, copied away from the source tree, built against that prefix alone and run;
# the installed sotool finds its data in the prefix. Not in sanitizer builds: the installed
# libraries would need the sanitizer runtimes in every consumer.
if(SOMOD_BUILD_SOTOOL AND NOT SOMOD_SANITIZE AND NOT SOMOD_FUZZ)
  add_test(NAME Install.EmbedTheRuntimeFromAnInstalledPrefix
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DGENERATOR=${CMAKE_GENERATOR}
                   -DCOMPILER=${CMAKE_CXX_COMPILER} -DVERSION=${PROJECT_VERSION} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -DGUI=${SOMOD_BUILD_GUI} -DPYTHON=${SOMOD_PYTHON_EXECUTABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/installandembed.cmake)
  set_tests_properties(Install.EmbedTheRuntimeFromAnInstalledPrefix PROPERTIES LABELS install TIMEOUT 600)
endif()

# scripts/check-packages.py (run by scripts/test-all.sh) refuses a build that used a package
# install-deps.sh does not name: here Qt6OpenGL, which Qt3D's CMake package needs and which a
# fresh Debian 12 machine lacked before install-deps.sh named libqt6opengl6-dev.
find_program(SOMOD_DPKG_QUERY dpkg-query)
find_program(SOMOD_APT_CACHE apt-cache)
find_program(SOMOD_PACKAGE_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SOMOD_BUILD_GUI AND SOMOD_DPKG_QUERY AND SOMOD_APT_CACHE AND SOMOD_PACKAGE_PYTHON)
  add_test(NAME Packages.TheCheckRefusesAPackageInstallDepsLeavesOut
           COMMAND ${SOMOD_PACKAGE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-packages.py
                   --set test --without libqt6opengl6-dev ${PROJECT_BINARY_DIR})
  set_tests_properties(Packages.TheCheckRefusesAPackageInstallDepsLeavesOut PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "Qt6OpenGLConfig.cmake \\(Qt6OpenGL_DIR in [^)]*CMakeCache.txt\\) comes from libqt6opengl6-dev, which the 'test' packages of scripts/install-deps.sh do not install")
  # A library linked through a link of a -dev package (libz.so -> libz.so.1): it is the -dev
  # package that must be installed, not the library's own (a fresh machine lacked zlib1g-dev).
  # python3-dev depends on zlib1g-dev (through libpython3.11-dev): it is left out too.
  add_test(NAME Packages.TheCheckWantsTheDevelopmentPackageOfALinkedLibrary
           COMMAND ${SOMOD_PACKAGE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-packages.py
                   --set test --without zlib1g-dev --without python3-dev ${PROJECT_BINARY_DIR})
  set_tests_properties(Packages.TheCheckWantsTheDevelopmentPackageOfALinkedLibrary PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "libz.so \\(linked into [^)]+\\) comes from zlib1g-dev, which the 'test' packages")
endif()
