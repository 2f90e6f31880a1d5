# Host tools of the planner: they use the OS, iostreams and a JSON library,
# which the planner itself never does.
find_package(nlohmann_json 3 REQUIRED)

add_executable(vigil-solve
  vigil_solve.cpp solve_args.cpp solve_oncoming.cpp solve_intersection.cpp solve_merge.cpp)
target_link_libraries(vigil-solve PRIVATE vigil_planner vigil::prebuilt vigil_scenario_file vigil_warnings
                                          nlohmann_json::nlohmann_json)
