# Host and aarch64 Linux: monotonic clock, the timer watchdog, stdout.
# Built like the firmware that links it (no exceptions, no RTTI).
add_library(vigil_hal_posix STATIC posix_clock.cpp realtime.cpp timer_watchdog.cpp)
target_link_libraries(vigil_hal_posix PUBLIC vigil_hal
                                      PRIVATE vigil_freestanding $<BUILD_INTERFACE:vigil_warnings>)
