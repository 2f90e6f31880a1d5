# vigil-bench: numbers, not assertions; never registered with ctest.
find_package(benchmark REQUIRED)
add_executable(vigil-bench vigil_bench.cpp)
target_link_libraries(vigil-bench PRIVATE vigil_planner vigil::prebuilt vigil_warnings benchmark::benchmark)
