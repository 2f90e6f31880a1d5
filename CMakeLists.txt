cmake_minimum_required(VERSION 3.25)
project(vigil VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
# Installed headers keep their paths: #include "planner/..." as in this tree.
set(VIGIL_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/vigil)

option(VIGIL_BUILD_TESTS "GoogleTest suites, run by ctest" ON)
option(VIGIL_BUILD_TOOLS "Host tools (vigil-solve, ...)" ON)
option(VIGIL_BUILD_BENCH "Google Benchmark target vigil-bench (never in ctest)" ON)
option(VIGIL_LONG_TESTS "Whole-game tests that take minutes under sanitizers" ON)
option(VIGIL_SANITIZE "AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VIGIL_CAMPAIGN_TEST "The 160-run SIL campaign as a ctest test (label campaign, ~4 min)" OFF)

# Eigen is header-only: point at its folder directly so cross builds, whose
# find-root hides the host's CMake packages, see the same headers.
find_path(VIGIL_EIGEN_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  include(toolchain/cortex-m7/check_flags.cmake)
endif()

add_library(vigil_warnings INTERFACE)
target_compile_options(vigil_warnings INTERFACE -Wall -Wextra -Werror)

# One rounding per operation on every target. aarch64 and the Cortex-M7 would
# otherwise fuse multiply-adds where x86-64 cannot, and the solver's iterate
# at its sensitive points (a start inside the proximity radius, the hard
# sweep points) then ends somewhere else on each target.
add_compile_options(-ffp-contract=off)

if(VIGIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(planner)
add_subdirectory(hal)
add_subdirectory(firmware)
include(toolchain/package/install.cmake)
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(sim_mujoco)  # skipped with a message when MuJoCo is absent
endif()

if(VIGIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
