# The simulation library (no Qt): compiled definitions, instances, plan threads, users.
add_library(somod_runtime
  src/actor/kinematicactor.cpp
  src/agactors.cpp
  src/agcall.cpp
  src/agdialog.cpp
  src/agknown.cpp
  src/agwords.cpp
  src/agsmartobjects.cpp
  src/agworld.cpp
  src/definition.cpp
  src/directinteraction.cpp
  src/directuser.cpp
  src/instance.cpp
  src/interpreter.cpp
  src/reach.cpp
  src/scenarioplayer.cpp
  src/scenarioreader.cpp
  src/scenariowriter.cpp
  src/scene.cpp
  src/trace.cpp
  src/truststore.cpp
  src/user.cpp
)
add_library(somod::runtime ALIAS somod_runtime)
# The articulated actor's skeleton, inverse kinematics and push action (issue 4; docs/ik.md).
target_sources(somod_runtime PRIVATE
  src/actor/humanoid.cpp
  src/actor/ik.cpp
  src/actor/lookaction.cpp
  src/actor/pushaction.cpp
  src/actor/sitaction.cpp
  src/actor/keyframe.cpp
  src/actor/skeleton.cpp
)
target_include_directories(somod_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(somod_runtime PUBLIC somod::formats Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:somod_options> $<BUILD_INTERFACE:somod_coverage>)
somod_install_library(somod_runtime runtime somodTargets)
somod_install_headers()

# aglib, the Python binding, which sotool and soview embed.
if(SOMOD_BUILD_SOTOOL OR SOMOD_BUILD_GUI)
  add_subdirectory(python)
endif()
if(SOMOD_BUILD_SOTOOL)
  add_subdirectory(sotool)
endif()
if(SOMOD_BUILD_GUI)
  add_subdirectory(view)
  add_subdirectory(viewer)
endif()

# The test actor (issue 4; docs/actor.md): the body from a BVH and its joint mapping, the walk,
# hand shapes, the resources folder, the articulated actor.
target_sources(somod_runtime PRIVATE
  src/actor/articulatedactor.cpp
  src/actor/bvhskeleton.cpp
  src/actor/hand.cpp
  src/jsonfields.cpp
  src/actor/mapping.cpp
  src/actor/resources.cpp
  src/actor/walkcycle.cpp
)
