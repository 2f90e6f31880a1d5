# The telemetry link (label "unit" for what needs no DDS, "telemetry" for
# what runs Cyclone DDS): the ring, the DDS sink, the monitor end to end.
find_package(Threads REQUIRED)
vigil_test(vigil-test-spsc-ring unit spsc_ring_test.cpp)
target_link_libraries(vigil-test-spsc-ring PRIVATE vigil_hal Threads::Threads)
