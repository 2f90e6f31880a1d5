# Bare-metal Cortex-M7 with double-precision FPU (QEMU mps2-an500). The
# linker script and start-up code belong to each image (vigil_m7_image in
# toolchain/cortex-m7/m7_image.cmake), not here, so try_compile stays simple.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# Without an image's start-up code and linker script nothing links, so the
# compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(vigil_m7_cpu_flags "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
# -fno-use-cxa-atexit: a static object with a destructor would otherwise
# need __dso_handle. -Wno-psabi: GCC's note about the ABI of std::pair
# passing changed in GCC 7 says nothing about our code.
set(vigil_m7_common_flags "${vigil_m7_cpu_flags} -ffunction-sections -fdata-sections -Wno-psabi")
set(CMAKE_C_FLAGS_INIT "${vigil_m7_common_flags}")
set(CMAKE_CXX_FLAGS_INIT
    "${vigil_m7_common_flags} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# ctest runs images on QEMU's mps2-an500; the image's exit code is main's.
set(CMAKE_CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_LIST_DIR}/qemu-m7.sh)
