# Cortex-M7 on QEMU mps2-an500: SysTick clock, CMSDK watchdog, semihosting console
# and vigil_m7_image() for the images that use them.
add_library(vigil_hal_baremetal STATIC
  cmsdk_watchdog.cpp
  semihosting.cpp
  systick_clock.cpp)
target_link_libraries(vigil_hal_baremetal PUBLIC vigil_hal PRIVATE $<BUILD_INTERFACE:vigil_warnings>)
# Frames of the backend show up in each image's stack-<target>.txt.
target_compile_options(vigil_hal_baremetal PRIVATE -fstack-usage)

include(${PROJECT_SOURCE_DIR}/toolchain/cortex-m7/m7_image.cmake)
