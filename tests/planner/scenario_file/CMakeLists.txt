# Scenario files (planner/tools/scenario_file): the loader's messages and its
# round trip with the built-in headers. Label "unit": no solve, so it also
# runs under the sanitizers (host-debug), where the tools are off.
vigil_test(vigil-test-scenario-file unit scenario_file_test.cpp)
target_link_libraries(vigil-test-scenario-file PRIVATE vigil_scenario_file)
target_compile_definitions(vigil-test-scenario-file PRIVATE
  VIGIL_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sim_mujoco/scenarios")
