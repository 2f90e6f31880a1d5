# HAL interfaces (header-only, allocation-free) and the backends this
# target can carry.
add_library(vigil_hal INTERFACE)
add_library(vigil::hal ALIAS vigil_hal)
target_include_directories(vigil_hal INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)

# Tests' backend: a clock stepped by hand, scripted sensors, recorders.
add_library(vigil_hal_fake INTERFACE)
target_link_libraries(vigil_hal_fake INTERFACE vigil_hal)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(baremetal)
else()
  add_subdirectory(posix)
  # The DDS link needs Cyclone DDS for the target; Debian ships it for the
  # host only, so cross builds leave it out.
  if(CMAKE_CROSSCOMPILING)
    message(STATUS "Cross build: the Cyclone DDS telemetry link is host-only, not built")
  else()
    add_subdirectory(dds)
  endif()
endif()
