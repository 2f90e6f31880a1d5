# `cmake --install build/<preset> --prefix DIR` installs what an ECU project
# builds against: the planner, HAL and firmware headers, this target's HAL
# backend and prebuilt kernels, and a CMake package for them:
#
#   find_package(vigil 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE vigil::planner vigil::firmware vigil::freestanding)
#
# Host-only parts (the tools, benchmarks, SIL and the DDS link) stay out.
include(CMakePackageConfigHelpers)

set(VIGIL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/vigil)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(other_backend posix)
  set(backend vigil_hal_baremetal)
else()
  set(other_backend baremetal)
  set(backend vigil_hal_posix)
endif()

install(DIRECTORY planner DESTINATION ${VIGIL_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN tools EXCLUDE PATTERN bench EXCLUDE)
install(DIRECTORY hal DESTINATION ${VIGIL_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN dds EXCLUDE PATTERN ${other_backend} EXCLUDE)
install(DIRECTORY firmware DESTINATION ${VIGIL_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN targets EXCLUDE PATTERN bench EXCLUDE)

set(exported vigil_planner vigil_freestanding vigil_hal vigil_hal_fake vigil_firmware ${backend})
if(TARGET vigil_prebuilt)
  list(APPEND exported vigil_prebuilt)
endif()
foreach(t IN LISTS exported)
  string(REGEX REPLACE "^vigil_" "" name ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${name})
endforeach()
install(TARGETS ${exported} EXPORT vigil-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT vigil-targets NAMESPACE vigil:: DESTINATION ${VIGIL_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/vigil-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vigil-config.cmake INSTALL_DESTINATION ${VIGIL_INSTALL_CMAKEDIR})
# Templates and struct layouts change between minor versions.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vigil-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vigil-config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/vigil-config-version.cmake
        DESTINATION ${VIGIL_INSTALL_CMAKEDIR})
