# The planner loop (header-only: templated on the game) and one main per
# target that wires backends to it.
add_library(vigil_firmware INTERFACE)
add_library(vigil::firmware ALIAS vigil_firmware)
target_link_libraries(vigil_firmware INTERFACE vigil_planner vigil_hal)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  if(COMMAND vigil_m7_image)
    vigil_m7_image(vigil-firmware-m7 targets/m7_main.cpp)
    target_link_libraries(vigil-firmware-m7 PRIVATE vigil_firmware)
  endif()
elseif(NOT VIGIL_SANITIZE)
  # Not in the sanitizer build: its tests run it on the real clock
  # (tests/firmware, tests/telemetry), which none does under the sanitizers.
  add_executable(vigil-firmware-host targets/host_main.cpp)
  target_link_libraries(vigil-firmware-host PRIVATE vigil_firmware vigil::prebuilt vigil_hal_posix
                                                    vigil_freestanding vigil_telemetry_link
                                                    vigil_warnings)
endif()

# The telemetry benchmark needs the DDS link (host builds with Cyclone DDS).
if(VIGIL_BUILD_BENCH AND TARGET vigil_dds)
  add_subdirectory(bench)
endif()
