# Every test runs from ctest (README: the test command). Unit tests check the
# math piece by piece; solver tests run whole games.

# Bare metal has no GoogleTest (no OS, no heap): its tests are images that
# QEMU runs, in target/.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(target)
  add_subdirectory(package)
  return()
endif()

if(CMAKE_CROSSCOMPILING)
  # Debian's libgtest is built for the host: build the target's own from
  # the sources libgtest-dev ships. It defines GTest::gtest and
  # GTest::gtest_main like find_package(GTest) does on the host.
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

# vigil_test(NAME src...): one GoogleTest executable, its cases registered
# with ctest one by one. Labels: "unit" (fast, also run under sanitizers)
# or "solver" (whole solves).
# vigil_test(name label [SERIAL] sources...): SERIAL runs each of its tests
# alone (RUN_SERIAL), for those that time themselves on the real clock.
function(vigil_test name label)
  cmake_parse_arguments(T "SERIAL" "" "" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  # vigil::prebuilt: the kernels of the units that include planner/prebuilt/kernels.hpp.
  target_link_libraries(${name} PRIVATE vigil_planner vigil::prebuilt vigil_warnings GTest::gtest
                                        GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(T_SERIAL)
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Counting allocation hooks for the "no heap" tests (an object library, so
# the replacements are always linked in).
add_library(vigil_test_support OBJECT support/counting_allocator.cpp)
target_include_directories(vigil_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vigil_test_support PRIVATE vigil_planner vigil_warnings)

add_subdirectory(planner)
add_subdirectory(firmware)
add_subdirectory(telemetry)
add_subdirectory(package)
if(TARGET vigil_sim_world)
  add_subdirectory(sim)
endif()
if(NOT VIGIL_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(timing)
endif()
