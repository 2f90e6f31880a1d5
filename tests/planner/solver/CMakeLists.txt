# Solver tests: whole games (label "solver"). Each TU that instantiates a
# K = 150 solver takes tens of seconds to compile, so each file holds few
# scenarios (oncoming, the smallest, unless a test needs another).

# No heap inside a solve: counting operator new / malloc hooks, and Eigen's
# run-time switch (the TU swaps the planner's EIGEN_NO_MALLOC for it).
vigil_test(vigil-test-no-heap solver no_heap_test.cpp)
target_compile_definitions(vigil-test-no-heap PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_link_libraries(vigil-test-no-heap PRIVATE vigil_test_support)

# Bad input, divergence and deadlines: clear status, nothing non-finite out.
vigil_test(vigil-test-bad-input solver bad_input_test.cpp)

# The stats describe the plan returned: its merit, no plan when there is none,
# warm multipliers that cannot be carried.
vigil_test(vigil-test-solve-stats solver solve_stats_test.cpp)

if(VIGIL_LONG_TESTS)
  # Same input, bit-identical output (cold, warm, reused workspace).
  vigil_test(vigil-test-determinism solver determinism_test.cpp)

  # The cold start settles every player; cold solves from a moving state.
  vigil_test(vigil-test-cold-start solver cold_start_test.cpp)

  # Step guards: the violation ceiling, dropped warm starts, a stall, the coasting tail.
  vigil_test(vigil-test-step-control solver step_control_test.cpp)

  # 200 receding-horizon re-solves with warm starts (math.md §7).
  vigil_test(vigil-test-receding-horizon solver receding_horizon_test.cpp)
  vigil_test(vigil-test-intersection-receding solver intersection_receding_test.cpp)
endif()

# Single precision: the same game converges in float and matches double.
vigil_test(vigil-test-float solver float_test.cpp)
