# The MuJoCo simulation of Vigil's world (host builds only). Debian's
# libmujoco-dev 2.2.2 provides the CMake package; it needs libqhull-dev
# installed as well, since its target lists a qhull include folder.
if(CMAKE_CROSSCOMPILING)
  message(STATUS "sim_mujoco: host only (Debian's MuJoCo is the build machine's): skipped")
  return()
endif()
find_package(mujoco QUIET)
if(NOT mujoco_FOUND)
  message(STATUS "sim_mujoco: MuJoCo not found (apt install libmujoco-dev libqhull-dev): skipped")
  return()
endif()

# The world: MJCF templates in models/ composed per WorldSpec, loaded, and
# read and driven in the planner's conventions.
add_library(vigil_sim_world STATIC
  world/mjcf_compose.cpp
  world/world_build.cpp
  world/world.cpp)
target_include_directories(vigil_sim_world PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(vigil_sim_world PUBLIC mujoco::mujoco PRIVATE vigil_warnings)
# Where the shipped templates live, for tests, tools and the SIL.
target_compile_definitions(vigil_sim_world PUBLIC
  VIGIL_SIM_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
add_subdirectory(sil)
