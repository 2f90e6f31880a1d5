# Cortex-M7 images run under QEMU mps2-an500 (label "target"), and proofs
# that the heap gates of vigil_m7_image catch a planted allocation.

vigil_m7_image(vigil-m7-smoke smoke_main.cpp)
target_link_libraries(vigil-m7-smoke PRIVATE vigil_planner)
# The target name makes ctest prepend CMAKE_CROSSCOMPILING_EMULATOR.
add_test(NAME vigil-m7-smoke COMMAND vigil-m7-smoke)

set(nm_gate ${PROJECT_SOURCE_DIR}/toolchain/check-no-heap.sh ${CMAKE_NM})
set(expect_failure ${PROJECT_SOURCE_DIR}/tests/support/expect_failure.sh)
set(pc_in_function ${PROJECT_SOURCE_DIR}/tests/support/pc_in_function.sh ${CMAKE_NM})

# The nm gate passes a clean image...
add_test(NAME vigil-m7-nm-gate-passes-smoke COMMAND ${nm_gate} $<TARGET_FILE:vigil-m7-smoke>)

# ...and fails one that links malloc and operator new. ALLOW_HEAP drops
# the --wrap and the build-time gate so the image can exist at all.
vigil_m7_image(vigil-m7-planted-heap ALLOW_HEAP planted_heap_main.cpp)
add_test(NAME vigil-m7-nm-gate-catches-malloc
  COMMAND ${expect_failure} "^  malloc$" ${nm_gate} $<TARGET_FILE:vigil-m7-planted-heap>)
add_test(NAME vigil-m7-nm-gate-catches-operator-new
  COMMAND ${expect_failure} "^  _Znwj" ${nm_gate} $<TARGET_FILE:vigil-m7-planted-heap>)

# The same source as a normal image: --wrap=malloc leaves __wrap_malloc
# undefined, so it must not link. Never part of "all"; the test builds it.
vigil_m7_image(vigil-m7-wrapped-heap planted_heap_main.cpp)
set_target_properties(vigil-m7-wrapped-heap PROPERTIES EXCLUDE_FROM_ALL ON)
add_test(NAME vigil-m7-wrap-makes-malloc-a-link-error
  COMMAND ${expect_failure} "undefined reference to `__wrap_malloc'"
          ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target vigil-m7-wrapped-heap)

# A crash is a line naming the fault and exit code 99, not a hang; the
# argument reaches main() through semihosting's command line.
vigil_m7_image(vigil-m7-fault fault_main.cpp)
add_test(NAME vigil-m7-stack-overflow-is-reported
  COMMAND ${expect_failure} --status 99 "vigil: fault: MemManage.*\\(stack overflow\\)"
          ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-m7-fault> overflow)
add_test(NAME vigil-m7-undefined-instruction-is-reported
  COMMAND ${expect_failure} --status 99 "vigil: fault: UsageFault .* pc=0x"
          ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-m7-fault> undefined)
# The fault entry takes the frame from the stack EXC_RETURN names: a fault on
# the process stack reports the pc stacked there.
add_test(NAME vigil-m7-process-stack-fault-reports-its-pc
  COMMAND ${pc_in_function} $<TARGET_FILE:vigil-m7-fault> undefined_on_process_stack
          "^vigil: fault: UsageFault" ${CMAKE_CROSSCOMPILING_EMULATOR}
          $<TARGET_FILE:vigil-m7-fault> process-stack)

# The hardware watchdog: a loop that stops kicking is ended by its NMI with
# a line and exit code 99, after the kicks it did get; one that keeps
# kicking never sees it.
vigil_m7_image(vigil-m7-watchdog watchdog_main.cpp)
add_test(NAME vigil-m7-watchdog-ends-a-hung-loop
  COMMAND ${expect_failure} --status 99
          "^vigil: fault: watchdog expired \\(the loop stopped kicking it\\) pc=0x[0-9a-f]{8}$"
          ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-m7-watchdog> hang)
# ... at the pc where it hung: inside the function that spins.
add_test(NAME vigil-m7-watchdog-reports-where-the-loop-hung
  COMMAND ${pc_in_function} $<TARGET_FILE:vigil-m7-watchdog> spin_without_kicking
          "^vigil: fault: watchdog expired" ${CMAKE_CROSSCOMPILING_EMULATOR}
          $<TARGET_FILE:vigil-m7-watchdog> hang)
# ... and only after the kicks stopped.
add_test(NAME vigil-m7-watchdog-waits-for-the-kicks-to-stop
  COMMAND ${expect_failure} --status 99 "^watchdog: kicked for 200 ms, now hanging"
          ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-m7-watchdog> hang)
add_test(NAME vigil-m7-watchdog-kicked-never-fires
  COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-m7-watchdog> kick)
set_tests_properties(vigil-m7-watchdog-kicked-never-fires PROPERTIES
  PASS_REGULAR_EXPRESSION "never fired" FAIL_REGULAR_EXPRESSION "fault")
# RESEN is set with INTEN (cmsdk_watchdog.cpp): an NMI that itself hangs
# would reset the chip at the second expiry.
add_test(NAME vigil-m7-watchdog-is-armed-to-reset
  COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-m7-watchdog> kick)
set_tests_properties(vigil-m7-watchdog-is-armed-to-reset PROPERTIES
  PASS_REGULAR_EXPRESSION "INTEN and RESEN set" FAIL_REGULAR_EXPRESSION "fault|not armed")
# A watchdog that never fires leaves the hung image running: a short timeout
# makes that a failure in seconds (it runs in 0.3 s).
set_tests_properties(vigil-m7-watchdog-ends-a-hung-loop vigil-m7-watchdog-reports-where-the-loop-hung
  vigil-m7-watchdog-waits-for-the-kicks-to-stop vigil-m7-watchdog-kicked-never-fires
  vigil-m7-watchdog-is-armed-to-reset PROPERTIES LABELS target TIMEOUT 30)

set_tests_properties(vigil-m7-smoke vigil-m7-nm-gate-passes-smoke vigil-m7-nm-gate-catches-malloc
  vigil-m7-nm-gate-catches-operator-new vigil-m7-wrap-makes-malloc-a-link-error
  vigil-m7-stack-overflow-is-reported vigil-m7-undefined-instruction-is-reported
  vigil-m7-process-stack-fault-reports-its-pc PROPERTIES LABELS target TIMEOUT 300)

# The firmware image: the oncoming game closed loop for 60 cycles with a
# 90 ms solve budget (the margin of the days when warm solves took up to
# ~85 ms of virtual time here; 20.3 ms at most on 2026-12-23),
# against the host build's run of the same configuration. Both run double
# precision; their libm differ, so positions agree to 1e-3 m, not bitwise.
set(VIGIL_HOST_REFERENCE ${PROJECT_SOURCE_DIR}/build/host-release/firmware-host-reference.txt
    CACHE FILEPATH "Result of vigil-firmware-host --cycles 60 --budget-ms 90 (host-release tests write it)")
add_test(NAME vigil-m7-firmware-matches-host
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_host.sh ${VIGIL_HOST_REFERENCE} 0.001
          ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-firmware-m7> 60 90)
set_tests_properties(vigil-m7-firmware-matches-host PROPERTIES LABELS target TIMEOUT 300)

# Command ticks (10 ms) that fall inside a solve are served from the
# solver's service calls every few steps of a sweep or rollout. Virtual time
# counts instructions, so the lateness is the same on every run: 461 us at
# most (before those calls, when only the polls between iterations served
# them: 11.2 ms, and 58 ticks over a period late; 984 us before the final
# cost pass and the loop's own rollouts called them). 1 ms is a tenth of
# the period.
add_test(NAME vigil-m7-commands-wait-at-most-a-millisecond
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/result_field_at_most.sh command_late_us_max 1000
          ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-firmware-m7> 60 90)
set_tests_properties(vigil-m7-commands-wait-at-most-a-millisecond PROPERTIES LABELS target
  TIMEOUT 300)

# A word that is not a count is refused before the loop starts (it was
# silently the default before): exit 2, naming it.
foreach(case "a-word=banana" "a-malformed-budget=60 9x" "a-third-number=60 90 5" "zero-cycles=0")
  string(REGEX REPLACE "=.*" "" name "${case}")
  string(REGEX REPLACE "^[^=]*=" "" bad "${case}")
  separate_arguments(words UNIX_COMMAND "${bad}")
  add_test(NAME vigil-m7-firmware-rejects-${name}
    COMMAND ${expect_failure} --status 2 "^vigil-firmware-m7: bad argument '"
            ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:vigil-firmware-m7> ${words})
  set_tests_properties(vigil-m7-firmware-rejects-${name} PROPERTIES LABELS target TIMEOUT 60)
endforeach()

# The image's code generation (Thumb-2, FPv5 double precision, hard-float
# ABI, no exceptions or RTTI) is the toolchain file's CMAKE_CXX_FLAGS_INIT,
# which a CMAKE_CXX_FLAGS on the command line replaces. Such a configure
# must stop naming the lost flags (toolchain/cortex-m7/check_flags.cmake),
# not fail later in the assembler or the heap gate, or build soft-float
# double.
add_test(NAME vigil-m7-configure-refuses-lost-cpu-flags
  COMMAND ${expect_failure} "lost the Cortex-M7 flags"
          ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/lost-cpu-flags
          -G ${CMAKE_GENERATOR} -DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
          -DCMAKE_BUILD_TYPE=Release -DVIGIL_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS=-g)
# ... and so must one that kept the CPU but not the FPU and ABI.
add_test(NAME vigil-m7-configure-refuses-soft-float-double
  COMMAND ${expect_failure} "lost the Cortex-M7 flags"
          ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/soft-float-double
          -G ${CMAKE_GENERATOR} -DCMAKE_TOOLCHAIN_FILE=${CMAKE_TOOLCHAIN_FILE}
          -DCMAKE_BUILD_TYPE=Release -DVIGIL_BUILD_TESTS=OFF
          "-DCMAKE_CXX_FLAGS=-mcpu=cortex-m7 -mthumb -fno-exceptions -fno-rtti")
set_tests_properties(vigil-m7-configure-refuses-lost-cpu-flags
  vigil-m7-configure-refuses-soft-float-double PROPERTIES LABELS target TIMEOUT 120)
