# Every test runs from ctest (README: the test command). Unit tests check the
# math piece by piece; solver tests run whole games.
find_package(GTest REQUIRED)
include(GoogleTest)

# vigil_test(NAME src...): one GoogleTest executable, its cases registered
# with ctest one by one. Labels: "unit" (fast, also run under sanitizers)
# or "solver" (whole solves).
function(vigil_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vigil_planner vigil_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(planner)
