# The planner's tests: unit/ checks each piece of the math, solver/ whole
# solves (heap, determinism, receding horizon, bad input), scenarios/ the
# paper's T_adv sweeps.
add_subdirectory(unit)
add_subdirectory(solver)
if(VIGIL_LONG_TESTS)
  add_subdirectory(scenarios)
endif()
if(TARGET vigil_scenario_file)
  add_subdirectory(scenario_file)
endif()
if(TARGET vigil-solve)
  add_subdirectory(tools)
endif()
