# The telemetry link (label "unit" for what needs no DDS, "telemetry" for
# what runs Cyclone DDS): the ring, the DDS sink, the monitor end to end.
find_package(Threads REQUIRED)
vigil_test(vigil-test-spsc-ring unit spsc_ring_test.cpp)
target_link_libraries(vigil-test-spsc-ring PRIVATE vigil_hal Threads::Threads)
# SIL's tee between its record and the link (no DDS needed).
vigil_test(vigil-test-tee-telemetry telemetry tee_telemetry_test.cpp)
target_link_libraries(vigil-test-tee-telemetry PRIVATE vigil_hal)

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

# What the monitor shows and records, fed samples directly (no DDS).
if(TARGET vigil_monitor_core)
  vigil_test(vigil-test-monitor telemetry monitor_test.cpp)
  target_link_libraries(vigil-test-monitor PRIVATE vigil_monitor_core)
endif()

# The loop on the fake HAL into the live link: no heap on the loop thread
# (both presets, like tests/firmware's no-heap test).
vigil_dds_test(vigil-test-loop-no-heap-dds firmware loop_no_heap_dds_test.cpp)
target_link_libraries(vigil-test-loop-no-heap-dds PRIVATE vigil_firmware vigil::prebuilt
                                                          vigil_test_support)

# A burst that overfills the ring: counted, not blocking. Compares loop
# timings, so not under the sanitizers.
if(NOT VIGIL_SANITIZE)
  vigil_dds_test(vigil-test-telemetry-burst telemetry burst_test.cpp)
  target_link_libraries(vigil-test-telemetry-burst PRIVATE vigil_firmware vigil::prebuilt)
endif()

# Between processes (check_link.py): a publisher (vigil-sil or
# vigil-firmware-host with --telemetry) and vigil-monitor recording. Real
# time and several processes: host-release only, not under sanitizers.
if(VIGIL_SANITIZE OR NOT TARGET vigil-monitor)
  return()
endif()
set(check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_link.py)
set(runs ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(monitor $<TARGET_FILE:vigil-monitor>)
set(fw $<TARGET_FILE:vigil-firmware-host>)
set(bad_uri "file://${CMAKE_CURRENT_SOURCE_DIR}/does-not-exist.xml")
# link_test(NAME DOMAIN ENV CASE-ARGS...): ENV is the CYCLONEDDS_URI to use.
function(link_test name domain uri)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS telemetry TIMEOUT 120
    ENVIRONMENT "CYCLONEDDS_URI=${uri}" RESOURCE_LOCK dds-domain-${domain})
endfunction()

if(TARGET vigil-sil)
  set(sil $<TARGET_FILE:vigil-sil>)
  set(sil_run --t-adv 0 --behavior cooperative --duration 5 --no-plots --quiet)
  link_test(telemetry-sil-loopback-loses-nothing 120 ${VIGIL_DDS_LOOPBACK_URI}
    ${check} loopback --domain 120 --monitor ${monitor} --out ${runs}/sil-loopback --min-unsolved 2 --
    ${sil} ${sil_run} --nan-window 2,2.3 --telemetry --domain 120 --out ${runs}/sil-loopback)
  link_test(telemetry-sil-link-down-runs-on 121 ${bad_uri}
    ${check} link-down --out ${runs}/sil-down --
    ${sil} ${sil_run} --telemetry --domain 121 --out ${runs}/sil-down)
  link_test(telemetry-sil-no-subscriber-runs-on 122 ${VIGIL_DDS_LOOPBACK_URI}
    ${check} no-subscriber --out ${runs}/sil-alone --
    ${sil} ${sil_run} --telemetry --domain 122 --out ${runs}/sil-alone)
endif()
link_test(telemetry-firmware-loopback-loses-nothing 123 ${VIGIL_DDS_LOOPBACK_URI}
  ${check} loopback --domain 123 --monitor ${monitor} --out ${runs}/fw-loopback --
  ${fw} --cycles 30 --telemetry --domain 123)
link_test(telemetry-firmware-bad-domain-runs-on 124 ${VIGIL_DDS_LOOPBACK_URI}
  ${check} link-down --out ${runs}/fw-down --
  ${fw} --cycles 20 --telemetry --domain 300)
link_test(telemetry-late-monitor-gets-history 125 ${VIGIL_DDS_LOOPBACK_URI}
  ${check} late-join --domain 125 --monitor ${monitor} --out ${runs}/late --after 5 --
  ${fw} --cycles 70 --telemetry --domain 125)
# --once prints a snapshot of a live run (add_test directly: the script's
# semicolons would split through a function's ARGN).
add_test(NAME telemetry-monitor-once-snapshot
  COMMAND sh -c "\"$0\" --cycles 40 --telemetry --domain 126 >/dev/null 2>&1 & sleep 1; \"$1\" --once --domain 126 --wait 20; s=$?; wait; exit $s"
          ${fw} ${monitor})
set_tests_properties(telemetry-monitor-once-snapshot PROPERTIES LABELS telemetry TIMEOUT 60
  ENVIRONMENT "CYCLONEDDS_URI=${VIGIL_DDS_LOOPBACK_URI}" RESOURCE_LOCK dds-domain-126
  PASS_REGULAR_EXPRESSION "mode +ACTIVE .*cycle rate +[0-9.]+ Hz.*solve +p50 [0-9.]+ ms +p99 [0-9.]+ ms +max")
# A record that cannot be written fails the monitor (exit 1) and says so.
add_test(NAME telemetry-monitor-record-write-fails
  COMMAND sh -c "\"$0\" --cycles 30 --telemetry --domain 127 >/dev/null 2>&1 & sleep 1; \"$1\" --domain 127 --until-done --wait 20 --no-view --record /dev/full; s=$?; wait; echo exit=$s"
          ${fw} ${monitor})
set_tests_properties(telemetry-monitor-record-write-fails PROPERTIES LABELS telemetry TIMEOUT 60
  ENVIRONMENT "CYCLONEDDS_URI=${VIGIL_DDS_LOOPBACK_URI}" RESOURCE_LOCK dds-domain-127
  PASS_REGULAR_EXPRESSION "writing /dev/full failed: the record is incomplete.*exit=1")
# Bad command lines: exit 2 with the flag, the value and what it takes
# (as vigil-sil says it), before any DDS. A domain past 232 overflows the
# default RTPS ports, which DDS would refuse later with exit 1. --help is
# not one (exit 0).
set(expect_failure ${PROJECT_SOURCE_DIR}/tests/support/expect_failure.sh)
set(domain_range "expected a DDS domain id, a whole number in \\[0, 232\\]")
foreach(case "--domain banana|bad value 'banana' for --domain: ${domain_range}"
             "--domain 300|bad value '300' for --domain: ${domain_range}"
             "--domain 233|bad value '233' for --domain: ${domain_range}"
             "--domain -1|bad value '-1' for --domain: ${domain_range}"
             "--domain 1.5|bad value '1.5' for --domain: ${domain_range}"
             "--domain|--domain needs a value"
             "--duration 0|bad value '0' for --duration: expected seconds in \\[0.01, 10000000\\]"
             "--wait nan|bad value 'nan' for --wait: expected seconds in \\[0.01, 100000\\]"
             "--refresh-ms 5|bad value '5' for --refresh-ms: expected a whole number of milliseconds in \\[10, 60000\\]"
             "--refresh-ms 20.5|bad value '20.5' for --refresh-ms: expected a whole number"
             "--record|--record needs a value"
             "--color|unknown argument '--color'")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 args)
  list(GET parts 1 message)
  string(MAKE_C_IDENTIFIER "${args}" id)
  separate_arguments(arg_list UNIX_COMMAND "${args}")
  add_test(NAME telemetry-monitor-rejects${id}
    COMMAND ${expect_failure} --status 2 "^vigil-monitor: ${message}" ${monitor} --once --wait 1 ${arg_list})
  set_tests_properties(telemetry-monitor-rejects${id} PROPERTIES LABELS telemetry TIMEOUT 30
    ENVIRONMENT "CYCLONEDDS_URI=${VIGIL_DDS_LOOPBACK_URI}")
endforeach()
# The domain from the environment is held to the same range.
foreach(value banana 300)
  add_test(NAME telemetry-monitor-rejects-env-domain-${value}
    COMMAND ${expect_failure} --status 2
            "^vigil-monitor: bad value '${value}' for VIGIL_DDS_DOMAIN: ${domain_range}"
            ${monitor} --once --wait 1)
  set_tests_properties(telemetry-monitor-rejects-env-domain-${value} PROPERTIES LABELS telemetry
    TIMEOUT 30 ENVIRONMENT "CYCLONEDDS_URI=${VIGIL_DDS_LOOPBACK_URI};VIGIL_DDS_DOMAIN=${value}")
endforeach()
add_test(NAME telemetry-monitor-help COMMAND ${monitor} --help)
set_tests_properties(telemetry-monitor-help PROPERTIES LABELS telemetry)
