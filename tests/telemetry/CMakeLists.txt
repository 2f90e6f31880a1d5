# The telemetry link (label "unit" for what needs no DDS, "telemetry" for
# what runs Cyclone DDS): the ring, the DDS sink, the monitor end to end.
find_package(Threads REQUIRED)
vigil_test(vigil-test-spsc-ring unit spsc_ring_test.cpp)
target_link_libraries(vigil-test-spsc-ring PRIVATE vigil_hal Threads::Threads)

if(NOT TARGET vigil_dds)
  return()
endif()

# Each DDS test executable joins a domain of its own on the loopback
# configuration, so parallel ctest runs never see each other: ids from 100
# up. Its gtest cases share that domain, so a resource lock keeps them from
# running at the same time.
set(vigil_dds_next_domain 100)
function(vigil_dds_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vigil_dds vigil_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  set(domain ${vigil_dds_next_domain})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} TIMEOUT 60
    RESOURCE_LOCK dds-domain-${domain}
    ENVIRONMENT "CYCLONEDDS_URI=${VIGIL_DDS_LOOPBACK_URI}")
  target_compile_definitions(${name} PRIVATE VIGIL_TEST_DDS_DOMAIN=${domain})
  math(EXPR next "${domain} + 1")
  set(vigil_dds_next_domain ${next} PARENT_SCOPE)
endfunction()

vigil_dds_test(vigil-test-dds-link telemetry dds_link_test.cpp)

# The loop on the fake HAL into the live link: no heap on the loop thread
# (both presets, like tests/firmware's no-heap test).
vigil_dds_test(vigil-test-loop-no-heap-dds firmware loop_no_heap_dds_test.cpp)
target_link_libraries(vigil-test-loop-no-heap-dds PRIVATE vigil_firmware vigil_test_support)

# A burst that overfills the ring: counted, not blocking. Compares loop
# timings, so not under the sanitizers.
if(NOT VIGIL_SANITIZE)
  vigil_dds_test(vigil-test-telemetry-burst telemetry burst_test.cpp)
  target_link_libraries(vigil-test-telemetry-burst PRIVATE vigil_firmware)
endif()
