# vigil-bench: numbers, not assertions; never registered with ctest.
find_package(benchmark REQUIRED)
add_executable(vigil-bench vigil_bench.cpp)
target_link_libraries(vigil-bench PRIVATE vigil_planner vigil::prebuilt vigil_warnings benchmark::benchmark)

# vigil-robustness: convergence away from the scenarios' exact starts (noisy
# x_0, noisy receding horizon); a table, no assertions.
add_executable(vigil-robustness robustness.cpp)
target_link_libraries(vigil-robustness PRIVATE vigil_planner vigil::prebuilt vigil_warnings)

# vigil-continuation: T_adv walked up, each point cold and warm from the
# previous one (where a game stops having a plan the solver finds); a table.
add_executable(vigil-continuation continuation.cpp)
target_link_libraries(vigil-continuation PRIVATE vigil_planner vigil::prebuilt vigil_warnings)

# vigil-starts: one game solved from a grid of first strategies (the ego
# braking, steering aside) instead of the cold start; a table.
add_executable(vigil-starts starts.cpp)
target_link_libraries(vigil-starts PRIVATE vigil_planner vigil::prebuilt vigil_warnings)

# vigil-anytime: the bench's warm re-solve stopped after a budget of
# iterations, against the same re-solve run to its end; a table.
add_executable(vigil-anytime anytime.cpp)
target_link_libraries(vigil-anytime PRIVATE vigil_planner vigil::prebuilt vigil_warnings)
