# The planner: header-only, freestanding (Eigen and OS-free standard headers).
add_library(vigil_planner INTERFACE)
add_library(vigil::planner ALIAS vigil_planner)
target_include_directories(vigil_planner INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${VIGIL_INSTALL_INCLUDEDIR}>)
target_include_directories(vigil_planner SYSTEM INTERFACE ${VIGIL_EIGEN_DIR})
# No heap inside Eigen: a dynamic allocation is an assertion failure (debug)
# and, with EIGEN_RUNTIME_NO_MALLOC, a switch the no-heap test turns off.
target_compile_definitions(vigil_planner INTERFACE EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)
# What the top-level CMakeLists.txt sets for this tree, for projects that
# build the planner's templates from an installed Vigil.
target_compile_options(vigil_planner INTERFACE -ffp-contract=off)

# Code that embeds the planner as firmware does.
add_library(vigil_freestanding INTERFACE)
target_compile_options(vigil_freestanding INTERFACE -fno-exceptions -fno-rtti)

# The solver's kernels for the built-in games, compiled once
# (planner/prebuilt/kernels.hpp): units that include that header link this.
# Only the games this build's users solve: the loop, tests and firmware
# everywhere; SIL, the scenario-file tests and the timing tests on the host;
# the other horizons and merge in the tools and the benchmark (no unit of
# host-debug, which builds neither, calls the intersection's K = 100
# kernels, whose unit there took 88 s to compile). The Cortex-M7 image
# compiles its one game itself.
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(games oncoming_150 oncoming_150_float)
  if(NOT CMAKE_CROSSCOMPILING)
    list(APPEND games intersection_150)
    if(VIGIL_BUILD_TOOLS OR VIGIL_BUILD_BENCH)
      list(APPEND games intersection_100 oncoming_100 merge_150 merge_100)
    endif()
  endif()
  # Which games the library holds, for kernels.hpp's extern declarations.
  list(TRANSFORM games PREPEND VIGIL_PREBUILT_ OUTPUT_VARIABLE held)
  list(TRANSFORM games PREPEND prebuilt/)
  list(TRANSFORM games APPEND .cpp)
  add_library(vigil_prebuilt STATIC ${games})
  add_library(vigil::prebuilt ALIAS vigil_prebuilt)
  target_link_libraries(vigil_prebuilt PUBLIC vigil_planner
                                       PRIVATE vigil_freestanding $<BUILD_INTERFACE:vigil_warnings>)
  target_compile_definitions(vigil_prebuilt PUBLIC ${held})
endif()

# Not on bare metal: no file system for the table, and a program there
# needs an image's start-up code and linker script (vigil_m7_image).
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  # sizeof(Workspace) per built-in scenario, printed on every build that
  # changes the planner, and written where the README table comes from.
  add_executable(vigil-workspace-sizes tools/workspace_sizes.cpp)
  target_link_libraries(vigil-workspace-sizes PRIVATE vigil_planner vigil_freestanding vigil_warnings)
  add_custom_command(TARGET vigil-workspace-sizes POST_BUILD
    COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-workspace-sizes>
            ${CMAKE_BINARY_DIR}/workspace-sizes.txt
    COMMENT "Workspace sizes (bytes)"
    VERBATIM)
endif()

# Scenario files (JSON) for the host tools. Defined outside VIGIL_BUILD_TOOLS
# because vigil-sil links it too, and vigil-sil and the loader's tests also
# build under the sanitizers (host-debug), where the tools are off.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(vigil_scenario_file STATIC tools/scenario_file.cpp)
  target_link_libraries(vigil_scenario_file PUBLIC vigil_planner nlohmann_json::nlohmann_json
                                            PRIVATE vigil_warnings)
endif()

if(VIGIL_BUILD_TOOLS AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(tools)
endif()

if(VIGIL_BUILD_BENCH AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(bench)
endif()
