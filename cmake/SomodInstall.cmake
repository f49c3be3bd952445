# What `cmake --install` puts where: programs in bin/, the libraries and their headers, the
# data in share/somod/, and the CMake package that find_package(somod CONFIG) reads
# (somod::common, somod::formats, somod::runtime; somod::geometry as the component geometry).
include(CMakePackageConfigHelpers)

set(SOMOD_DATA_DIR ${CMAKE_INSTALL_DATADIR}/somod)
set(SOMOD_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/somod)
# The Python module aglib, where Debian's python3 looks (under the prefix /usr, or on PYTHONPATH).
set(SOMOD_PYTHON_DIR lib/python3/dist-packages)

# somod_stage_data(SOURCE DESTINATION [EXCLUDE NAME...]): the files of SOURCE go to
# share/somod/DESTINATION, in the install and in the build tree (copied when CMake runs, and
# again when one of them changes); the folders named after EXCLUDE stay behind.
function(somod_stage_data source destination)
  cmake_parse_arguments(ARG "" "" "EXCLUDE" ${ARGN})
  set(target ${PROJECT_BINARY_DIR}/${SOMOD_DATA_DIR}/${destination})
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${source} ${source}/*)
  set(excluded)
  foreach(folder IN LISTS ARG_EXCLUDE)
    list(FILTER files EXCLUDE REGEX "^${folder}/")
    list(APPEND excluded PATTERN ${folder} EXCLUDE)
  endforeach()
  foreach(file IN LISTS files)
    configure_file(${source}/${file} ${target}/${file} COPYONLY)
  endforeach()
  install(DIRECTORY ${source}/ DESTINATION ${SOMOD_DATA_DIR}/${destination} ${excluded})
endfunction()

# somod_install_library(TARGET NAME EXPORT): the library as somod::NAME in the export set
# EXPORT. Position-independent, so that a consumer may link it into a shared library.
function(somod_install_library target name export)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT ${export}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# somod_install_headers(): the public headers of the current folder's include/.
function(somod_install_headers)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.h" PATTERN "*.def")
endfunction()

# The package files, once every library is declared.
function(somod_install_package)
  install(EXPORT somodTargets NAMESPACE somod:: DESTINATION ${SOMOD_CMAKE_DIR})
  if(TARGET somod_geometry)
    install(EXPORT somodGeometryTargets NAMESPACE somod:: DESTINATION ${SOMOD_CMAKE_DIR})
  endif()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/somodConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/somodConfig.cmake
                                INSTALL_DESTINATION ${SOMOD_CMAKE_DIR} PATH_VARS SOMOD_DATA_DIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/somodConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/somodConfig.cmake ${PROJECT_BINARY_DIR}/somodConfigVersion.cmake
          DESTINATION ${SOMOD_CMAKE_DIR})
endfunction()
