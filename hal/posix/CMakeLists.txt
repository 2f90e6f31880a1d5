# Host and aarch64 Linux: monotonic clock, the timer watchdog, stdout.
# Not built with the firmware's -fno-rtti: SIL and the host tools link it
# too, and under UBSan's vptr check a call into an object whose vtable has
# no type info is reported as an invalid vptr (PosixClock, 2026-12-23).
# It throws nothing and uses no RTTI either way.
add_library(vigil_hal_posix STATIC posix_clock.cpp realtime.cpp timer_watchdog.cpp)
target_link_libraries(vigil_hal_posix PUBLIC vigil_hal PRIVATE $<BUILD_INTERFACE:vigil_warnings>)
