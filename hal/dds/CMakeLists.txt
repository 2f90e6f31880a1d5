# The Cyclone DDS telemetry link (host only): IDL types compiled by idlc,
# the ring-fed writer thread behind hal::TelemetrySink, and vigil-monitor.
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(STATUS "Cyclone DDS not found (Debian: cyclonedds-dev cyclonedds-tools): "
                 "the telemetry link, vigil-monitor and --telemetry are not built")
  return()
endif()
message(STATUS "Cyclone DDS ${CycloneDDS_VERSION}: building the telemetry link")

# Generated C: compiled without our warning flags.
enable_language(C)
idlc_generate(TARGET vigil_dds_idl FILES vigil_telemetry.idl DEFAULT_EXTENSIBILITY final)

find_package(Threads REQUIRED)
add_library(vigil_dds STATIC dds_telemetry.cpp messages.cpp telemetry_subscriber.cpp topics.cpp)
add_library(vigil::dds ALIAS vigil_dds)
target_link_libraries(vigil_dds PUBLIC vigil_hal CycloneDDS::ddsc Threads::Threads
                                PRIVATE vigil_dds_idl vigil_warnings)
target_include_directories(vigil_dds PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(vigil_dds vigil_dds_idl_generate)
# The checked-in loopback configuration, for tests and users (README).
set(VIGIL_DDS_LOOPBACK_URI "file://${CMAKE_CURRENT_SOURCE_DIR}/loopback.xml" CACHE INTERNAL "")
