#pragma once
// vigil-monitor --record: every sample as one JSON line, tagged with its
// topic and the monitor's receive time; lost samples as "gap" lines.
#include <string>

#include "vigil_telemetry.h"

namespace vigil::monitor {

std::string record_line(const vigil_telemetry_PlannerStatus& s, double rx_s);
std::string record_line(const vigil_telemetry_Event& e, double rx_s);
std::string record_line(const vigil_telemetry_PlannedTrajectory& p, double rx_s);
std::string record_line(const vigil_telemetry_VehicleState& v, double rx_s);
std::string gap_line(const char* topic, std::uint32_t missing, std::uint32_t before_seq,
                     double rx_s);

}  // namespace vigil::monitor
