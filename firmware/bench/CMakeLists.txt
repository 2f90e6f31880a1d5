# vigil-telemetry-bench (never in ctest): toolchain/run-telemetry-bench.sh.
add_executable(vigil-telemetry-bench telemetry_bench.cpp)
target_link_libraries(vigil-telemetry-bench PRIVATE vigil_firmware vigil::prebuilt vigil_hal_posix
                                                    vigil_telemetry_link vigil_warnings)
