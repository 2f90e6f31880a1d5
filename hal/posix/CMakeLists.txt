# Host and aarch64 Linux: monotonic clock, stdout.
add_library(vigil_hal_posix STATIC posix_clock.cpp realtime.cpp)
target_link_libraries(vigil_hal_posix PUBLIC vigil_hal PRIVATE $<BUILD_INTERFACE:vigil_warnings>)
