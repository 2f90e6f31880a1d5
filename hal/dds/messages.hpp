#pragma once
// hal frames to the IDL types (vigil_telemetry.idl) field by field; the
// static_asserts in messages.cpp keep the two vocabularies the same size.
#include "hal/telemetry.hpp"
#include "vigil_telemetry.h"

namespace vigil::hal::dds {

void to_message(const StatusFrame& in, vigil_telemetry_PlannerStatus& out);
void to_message(const EventFrame& in, vigil_telemetry_Event& out);
void to_message(const TrajectoryFrame& in, vigil_telemetry_PlannedTrajectory& out);
void to_message(const StatesFrame& in, vigil_telemetry_VehicleState& out);

}  // namespace vigil::hal::dds
