# Deadline tests on the real clock (label "timing"); not under sanitizers,
# whose slowdown is not what these measure.
vigil_test(vigil-test-deadline timing SERIAL deadline_test.cpp)
target_link_libraries(vigil-test-deadline PRIVATE vigil_firmware vigil_hal_posix)
