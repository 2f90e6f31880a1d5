# vigil-sil: the firmware loop, unchanged, against the MuJoCo world.
find_package(nlohmann_json REQUIRED)
add_library(vigil_sil STATIC
  behaviours.cpp
  campaign.cpp
  sil_metrics.cpp
  sil_options.cpp
  sil_run.cpp
  sim_hal.cpp)
target_link_libraries(vigil_sil PUBLIC vigil_sim_world vigil_firmware vigil_hal_posix
                                       vigil_scenario_file nlohmann_json::nlohmann_json
                               PRIVATE vigil::prebuilt vigil_telemetry_link vigil_warnings)
target_compile_definitions(vigil_sil PUBLIC
  VIGIL_SIM_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(vigil-sil vigil_sil.cpp)
target_link_libraries(vigil-sil PRIVATE vigil_sil vigil_warnings)
