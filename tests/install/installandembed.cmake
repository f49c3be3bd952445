# cmake -DBUILD= -DSOURCE= -DGENERATOR= -DCOMPILER= -DVERSION= -DLIBDIR= -DGUI= -DPYTHON= -P installandembed.cmake
# Fails (FATAL_ERROR) with what went wrong, and keeps its folder then; prints each step. Its
# folder is a new one under $TMPDIR (or /tmp), outside the source and build trees, so that
# anything the example's build takes from them shows.

function(run what)
  cmake_parse_arguments(ARG "" "OUTPUT;EXPECT_FAILURE" "COMMAND;ENVIRONMENT" ${ARGN})
  message(STATUS "${what}: ${ARG_COMMAND}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=SOMOD_RESOURCES ${ARG_ENVIRONMENT} ${ARG_COMMAND}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  if(ARG_EXPECT_FAILURE)
    if(result EQUAL 0)
      message(FATAL_ERROR "${what} succeeded, and it should not have:\n${output}${errors}")
    endif()
  elseif(NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result}):\n${output}${errors}")
  endif()
  if(ARG_OUTPUT)
    set(${ARG_OUTPUT} "${output}${errors}" PARENT_SCOPE)
  endif()
endfunction()

function(expect_file path)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "the install has no ${path}")
  endif()
endfunction()

set(temporary $ENV{TMPDIR})
if(NOT temporary)
  set(temporary /tmp)
endif()
string(RANDOM LENGTH 10 suffix)
set(WORK ${temporary}/somod-install-test-${suffix})
file(MAKE_DIRECTORY ${WORK})
message(STATUS "working in ${WORK}")
set(prefix ${WORK}/prefix)
run("install" COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})

# The layout: programs, data, libraries, headers and the package.
set(expected bin/sotool share/somod/hands/Grasp.json share/somod/actions/Reach.json
    share/somod/actors/walkfwd.bvh share/somod/actors/NOTICE-SIG.txt share/somod/schema/somod-1.schema.json
    share/somod/templates/autodoor/autodoor.so share/somod/templates/desk/desk_main.iv
    include/somod/common/version.h include/somod/common/instructions.def include/somod/runtime/scene.h
    ${LIBDIR}/libsomod_common.a ${LIBDIR}/libsomod_formats.a ${LIBDIR}/libsomod_runtime.a
    ${LIBDIR}/libsomod_geometry.a ${LIBDIR}/cmake/somod/somodConfig.cmake ${LIBDIR}/cmake/somod/somodConfigVersion.cmake)
if(GUI)
  list(APPEND expected bin/somod bin/soview share/applications/somod.desktop share/mime/packages/somod.xml
       share/icons/hicolor/scalable/apps/somod.svg share/icons/hicolor/48x48/apps/somod.png)
endif()
foreach(file IN LISTS expected)
  expect_file(${prefix}/${file})
endforeach()
if(EXISTS ${prefix}/share/somod/templates/tools)
  message(FATAL_ERROR "the install holds the templates' tools/, which are for somod's developers")
endif()

# The installed sotool: its version, and its data from the prefix (the articulated actor
# needs hands, actions and the actor's files). With the prefix's actors/ gone it must fail:
# it read the prefix, not the build or source tree.
run("sotool --version" COMMAND ${prefix}/bin/sotool --version OUTPUT version_output)
if(NOT version_output STREQUAL "sotool ${VERSION}\n")
  message(FATAL_ERROR "sotool --version printed '${version_output}', not 'sotool ${VERSION}'")
endif()
file(WRITE ${WORK}/door.json
  "{\"frames\": 1000, \"objects\": [{\"name\": \"door\", \"file\": \"${prefix}/share/somod/templates/autodoor/autodoor.so\"}],
    \"actors\": [{\"name\": \"bob\", \"position\": [-2000, 0, 300], \"yaw\": 90}],
    \"requests\": [{\"frame\": 0, \"actor\": \"bob\", \"object\": \"door\", \"interaction\": \"enter\"}]}\n")
run("installed sotool play" COMMAND ${prefix}/bin/sotool play ${WORK}/door.json OUTPUT played)
if(NOT played MATCHES "\"status\": *\"done\"")
  message(FATAL_ERROR "the installed sotool did not play the door to its end:\n${played}")
endif()

# aglib (issue 16): plain python3 imports the installed module, which finds the templates and the
# actor in the prefix; the installed sotool runs the same script with the module built in.
file(GLOB module ${prefix}/lib/python3/dist-packages/aglib*.so)
if(NOT module)
  message(FATAL_ERROR "the install has no lib/python3/dist-packages/aglib*.so")
endif()
file(WRITE ${WORK}/door.py
  "from aglib import *\nbob = vhnew('bob', '', -2000, 300, 1, 0)\ndoor = sonew('door', 'autodoor/autodoor.so')\n"
  "sointeract(door, bob, 'enter')\nsowait(door)\nprint('entered at', lastframe(), vogetpos(bob)[:2])\n")
set(python_path PYTHONPATH=${prefix}/lib/python3/dist-packages)
run("import aglib from the install" COMMAND ${PYTHON} ${WORK}/door.py ENVIRONMENT ${python_path} OUTPUT imported)
if(NOT imported MATCHES "^entered at [0-9]+ \\[")
  message(FATAL_ERROR "python3 with the installed aglib did not go through the door:\n${imported}")
endif()
run("installed sotool script" COMMAND ${prefix}/bin/sotool script ${WORK}/door.py OUTPUT scripted)
if(NOT scripted STREQUAL imported)
  message(FATAL_ERROR "sotool script printed\n${scripted}\nand python3 with the module\n${imported}")
endif()

file(RENAME ${prefix}/share/somod/actors ${WORK}/actors-moved)
run("installed sotool play without the prefix's actors" COMMAND ${prefix}/bin/sotool play ${WORK}/door.json
    EXPECT_FAILURE TRUE OUTPUT refused)
run("the installed aglib without the prefix's actors" COMMAND ${PYTHON} ${WORK}/door.py ENVIRONMENT ${python_path}
    EXPECT_FAILURE TRUE OUTPUT python_refused)
file(RENAME ${WORK}/actors-moved ${prefix}/share/somod/actors)
message(STATUS "without share/somod/actors: ${refused}${python_refused}")

# examples/embed, copied out of the source tree, against the prefix alone.
file(COPY ${SOURCE}/examples/embed DESTINATION ${WORK})
run("configure the embedding example"
    COMMAND ${CMAKE_COMMAND} -S ${WORK}/embed -B ${WORK}/embed-build -G ${GENERATOR}
            -DCMAKE_CXX_COMPILER=${COMPILER} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
            -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${WORK}/embed-build/CMakeCache.txt found REGEX "^somod_DIR:")
if(NOT found STREQUAL "somod_DIR:PATH=${prefix}/${LIBDIR}/cmake/somod")
  message(FATAL_ERROR "the example found somod elsewhere: ${found}")
endif()
run("build the embedding example" COMMAND ${CMAKE_COMMAND} --build ${WORK}/embed-build)
file(GLOB build_files ${WORK}/embed-build/build.ninja ${WORK}/embed-build/CMakeFiles/embed.dir/flags.make)
file(READ ${build_files} commands)
foreach(tree ${SOURCE} ${BUILD})
  string(FIND "${commands}" "${tree}/" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the example's build uses ${tree}, not only the installed prefix")
  endif()
endforeach()
run("run the embedding example" COMMAND ${WORK}/embed-build/embed OUTPUT embedded)
message(STATUS "embed printed:\n${embedded}")
if(NOT embedded MATCHES "'enter' on .*autodoor.so is done at frame [0-9]+")
  message(FATAL_ERROR "the example did not report the door entered:\n${embedded}")
endif()
file(REMOVE_RECURSE ${WORK})
