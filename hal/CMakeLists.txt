# HAL interfaces (header-only, allocation-free) and the backends this
# target can carry.
add_library(vigil_hal INTERFACE)
add_library(vigil::hal ALIAS vigil_hal)
target_include_directories(vigil_hal INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${VIGIL_INSTALL_INCLUDEDIR}>)

# Tests' backend: a clock stepped by hand, scripted sensors, recorders.
add_library(vigil_hal_fake INTERFACE)
target_link_libraries(vigil_hal_fake INTERFACE vigil_hal)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(baremetal)
else()
  add_subdirectory(posix)
  add_subdirectory(dds)  # the link itself only on the host, with Cyclone DDS
endif()
