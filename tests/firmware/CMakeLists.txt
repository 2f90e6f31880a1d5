# The planner loop on the fake HAL (label "firmware").
set(expect_failure ${PROJECT_SOURCE_DIR}/tests/support/expect_failure.sh)
function(vigil_firmware_test name)
  vigil_test(${name} firmware ${ARGN})
  target_link_libraries(${name} PRIVATE vigil_firmware)
endfunction()

vigil_firmware_test(vigil-test-loop-modes loop_modes_test.cpp)

# SAFE_STOP in the loop: braking with bad sensors, what it keeps reporting.
vigil_firmware_test(vigil-test-loop-safe-stop loop_safe_stop_test.cpp)

# The executed plan's copy and what it gives back to a warm start.
vigil_firmware_test(vigil-test-active-plan active_plan_test.cpp)

# The clearance an unconverged plan keeps from the others' benign prediction.
vigil_firmware_test(vigil-test-benign-clearance benign_clearance_test.cpp)

# The bodies every plan keeps apart from the others' benign prediction.
vigil_firmware_test(vigil-test-body-clearance body_clearance_test.cpp)

# The minimal-risk manoeuvre's command, by hand.
vigil_firmware_test(vigil-test-safe-stop safe_stop_test.cpp)

# The targets' console lines, built without printf.
vigil_firmware_test(vigil-test-text-line text_line_test.cpp)

# 1,000 cycles under counting allocation hooks: zero after INIT.
vigil_firmware_test(vigil-test-loop-no-heap loop_no_heap_test.cpp)
target_link_libraries(vigil-test-loop-no-heap PRIVATE vigil_test_support)

# The firmware target itself, closed loop on the real clock: 6 s of the
# oncoming game must end in control with the cars apart (exit 0). Under a
# cross build ctest runs it through CMAKE_CROSSCOMPILING_EMULATOR.
# Real time: not under sanitizers, whose slowdown makes solves overrun.
if(TARGET vigil-firmware-host AND NOT VIGIL_SANITIZE)
  # Under qemu-aarch64 (user-mode emulation, ~25x slower than native) warm
  # solves take 55-95 ms and a cold one most of a second, so whether the run
  # ends in control measures the emulator, not the firmware: there the test
  # asserts that the aarch64 loop runs its 60 cycles to a result line; its
  # gaps between kicks reach ~130 ms there, so the watchdog gets 1 s.
  # Deadlines are asserted by tests/timing (host) and the icount-timed
  # Cortex-M7 image.
  if(CMAKE_CROSSCOMPILING)
    add_test(NAME firmware-host-oncoming
      COMMAND vigil-firmware-host --cycles 60 --budget-ms 90 --watchdog-ms 1000)
    set(expect "result mode=[A-Z_]+ min_separation_m=[0-9.]+ .* cycles=60 ")
  else()
    add_test(NAME firmware-host-oncoming COMMAND vigil-firmware-host --cycles 60)
    set(expect "result mode=ACTIVE .* overruns=0 .*fallbacks=0")
  endif()
  set_tests_properties(firmware-host-oncoming PROPERTIES LABELS "target" RUN_SERIAL TRUE
    PASS_REGULAR_EXPRESSION "${expect}")
  # The reference the Cortex-M7 image is compared with (tests/target).
  if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME firmware-host-reference
    COMMAND sh -c "\"$0\" --cycles 60 --budget-ms 90 > \"$1\"; status=$?; cat \"$1\"; exit $status"
            $<TARGET_FILE:vigil-firmware-host> ${CMAKE_BINARY_DIR}/firmware-host-reference.txt)
  set_tests_properties(firmware-host-reference PROPERTIES LABELS "target" RUN_SERIAL TRUE
    PASS_REGULAR_EXPRESSION "result mode=ACTIVE .* overruns=0 .*fallbacks=0")
  endif()
  # A bad command line is exit code 2 with the usage (expect_failure checks
  # the status, which PASS_REGULAR_EXPRESSION alone would not). A count of
  # cycles must be a whole number: 2.5 ran 2 cycles.
  set(firmware_host ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-firmware-host>)
  add_test(NAME firmware-host-bad-argument
    COMMAND ${expect_failure} --status 2 "bad argument '--cycles'" ${firmware_host} --cycles banana)
  add_test(NAME firmware-host-fractional-cycles
    COMMAND ${expect_failure} --status 2 "bad argument '--cycles'" ${firmware_host} --cycles 2.5)
  # The real binary's timer: a 1 ms watchdog cannot outlast a 100 ms cycle,
  # so the run is ended after its first kick.
  add_test(NAME firmware-host-watchdog-ends-a-loop-slower-than-it
    COMMAND ${expect_failure} --status 99 "^vigil: fault: watchdog expired"
            ${firmware_host} --cycles 5 --watchdog-ms 1)
  add_test(NAME firmware-host-zero-watchdog
    COMMAND ${expect_failure} --status 2 "bad argument '--watchdog-ms'" ${firmware_host} --watchdog-ms 0)
  # Asked for, the usage is an answer, not an error: exit 0.
  # (PASS_REGULAR_EXPRESSION alone would ignore the exit code.)
  list(JOIN firmware_host " " firmware_host_line)
  add_test(NAME firmware-host-help
    COMMAND sh -c "${firmware_host_line} --help 2>&1 | grep -q '^usage: vigil-firmware-host' && ${firmware_host_line} --help > /dev/null 2>&1")
  set_tests_properties(firmware-host-bad-argument firmware-host-fractional-cycles
    firmware-host-zero-watchdog firmware-host-watchdog-ends-a-loop-slower-than-it firmware-host-help
    PROPERTIES LABELS "target")
endif()

# The Linux targets' timer watchdog, tested as the M7's board watchdog is
# (tests/target): a loop that stops kicking is ended by it with a line and
# exit code 99, after the kicks it did get; one that keeps kicking never
# sees it. Also under the sanitizers, whose runtime must leave the handler
# its SIGALRM, and under qemu-aarch64, which emulates the timer and the
# signal. A watchdog that never fires leaves the hung loop spinning: the
# timeout makes that a failure in seconds (the hung run takes 0.25 s).
add_executable(vigil-timer-watchdog timer_watchdog_main.cpp)
target_link_libraries(vigil-timer-watchdog PRIVATE vigil_hal_posix vigil_freestanding
                                                   vigil_warnings)
set(timer_watchdog ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-timer-watchdog>)
add_test(NAME posix-watchdog-ends-a-hung-loop
  COMMAND ${expect_failure} --status 99 "^vigil: fault: watchdog expired" ${timer_watchdog} hang)
# ... and only after the kicks stopped.
add_test(NAME posix-watchdog-waits-for-the-kicks-to-stop
  COMMAND ${expect_failure} --status 99 "^watchdog: kicked for 200 ms, now hanging"
          ${timer_watchdog} hang)
add_test(NAME posix-watchdog-kicked-never-fires COMMAND ${timer_watchdog} kick)
set_tests_properties(posix-watchdog-kicked-never-fires PROPERTIES
  PASS_REGULAR_EXPRESSION "never fired" FAIL_REGULAR_EXPRESSION "fault"
  RUN_SERIAL TRUE)  # 30 ms of margin on the real clock: not beside another test
# The process's SIGALRM has one owner.
add_test(NAME posix-watchdog-refuses-a-second
  COMMAND ${expect_failure} --status 2 "SIGALRM already has a handler" ${timer_watchdog} twice)
set_tests_properties(posix-watchdog-ends-a-hung-loop posix-watchdog-waits-for-the-kicks-to-stop
  posix-watchdog-kicked-never-fires posix-watchdog-refuses-a-second PROPERTIES
  LABELS target TIMEOUT 30)
