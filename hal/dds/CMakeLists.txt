# The Cyclone DDS telemetry link (host only): IDL types compiled by idlc,
# the ring-fed writer thread behind hal::TelemetrySink, and vigil-monitor.
# vigil_telemetry_link is what programs' --telemetry opens; without Cyclone
# DDS (and in cross builds, whose sysroot has none) it only refuses.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(CycloneDDS QUIET)
endif()
if(NOT CycloneDDS_FOUND)
  if(CMAKE_CROSSCOMPILING)
    message(STATUS "Cross build: the Cyclone DDS telemetry link is host-only, not built")
  else()
    message(STATUS "Cyclone DDS not found (Debian: cyclonedds-dev cyclonedds-tools): "
                   "the telemetry link, vigil-monitor and --telemetry are not built")
  endif()
  add_library(vigil_telemetry_link STATIC telemetry_link_absent.cpp)
  target_link_libraries(vigil_telemetry_link PUBLIC vigil_hal PRIVATE vigil_warnings)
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
add_library(vigil_telemetry_link STATIC telemetry_link.cpp)
target_link_libraries(vigil_telemetry_link PUBLIC vigil_hal PRIVATE vigil_dds vigil_warnings)

# The checked-in loopback configuration, for tests and users (README).
set(VIGIL_DDS_LOOPBACK_URI "file://${CMAKE_CURRENT_SOURCE_DIR}/loopback.xml" CACHE INTERNAL "")

# vigil-monitor: the live view, --once and --record (host tool). Not in the
# sanitizer build, which runs none of its tests (tests/telemetry).
if(NOT VIGIL_SANITIZE)
  find_package(nlohmann_json REQUIRED)
  # What the monitor makes of the samples (view, record lines), apart from
  # its main so that tests/telemetry can feed it samples without DDS.
  add_library(vigil_monitor_core STATIC monitor/monitor_state.cpp monitor/record.cpp
                                        monitor/solve_histogram.cpp)
  target_link_libraries(vigil_monitor_core PUBLIC vigil_dds nlohmann_json::nlohmann_json
                                           PRIVATE vigil_warnings)
  add_executable(vigil-monitor monitor/monitor_main.cpp)
  target_link_libraries(vigil-monitor PRIVATE vigil_monitor_core vigil_warnings)
endif()
