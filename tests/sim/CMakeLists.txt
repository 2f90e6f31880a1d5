# The MuJoCo world (sim_mujoco/world), label "sim": models load, the car
# behaves like the planner's bicycle6, runs repeat bit for bit, errors are
# named, stepping allocates nothing. Host only (the parent adds this folder
# when vigil_sim_world exists).
function(vigil_sim_test name)
  vigil_test(${name} sim ${ARGN})
  target_link_libraries(${name} PRIVATE vigil_sim_world)
endfunction()

vigil_sim_test(vigil-test-sim-models models_load_test.cpp)
vigil_sim_test(vigil-test-sim-car-tracking car_tracks_bicycle_test.cpp)
vigil_sim_test(vigil-test-sim-pedestrian pedestrian_walks_unicycle_test.cpp)
vigil_sim_test(vigil-test-sim-reset reset_repeats_test.cpp)
vigil_sim_test(vigil-test-sim-load-errors load_errors_test.cpp)

# 10,000 steps under the counting allocation hooks (tests/support).
vigil_sim_test(vigil-test-sim-no-heap step_no_heap_test.cpp)
target_link_libraries(vigil-test-sim-no-heap PRIVATE vigil_test_support)

# The oncoming world's contacts and constraint-solver iterations, step by
# step; its mj_step time is printed, not asserted.
vigil_sim_test(vigil-test-sim-step-work step_work_test.cpp)

# The SIL's agents' controllers, paced clock and metrics on their own (where
# vigil-sil is built).
if(TARGET vigil_sil)
  vigil_test(vigil-test-sim-behaviours sim behaviours_test.cpp)
  target_link_libraries(vigil-test-sim-behaviours PRIVATE vigil_sil)
  vigil_test(vigil-test-sim-lane-bends sim lane_bends_test.cpp)
  target_link_libraries(vigil-test-sim-lane-bends PRIVATE vigil_sil)
  vigil_test(vigil-test-sim-paced-clock sim paced_clock_test.cpp)
  target_link_libraries(vigil-test-sim-paced-clock PRIVATE vigil_sil)
  vigil_test(vigil-test-sim-sil-metrics sim sil_metrics_test.cpp)
  target_link_libraries(vigil-test-sim-sil-metrics PRIVATE vigil_sil)
endif()

# vigil-sil end to end.
add_subdirectory(sil)
