#pragma once
// The subscribing side of the link (vigil-monitor, tests): one reader per
// topic with the publisher's QoS (topics.hpp), a waitset, and take() into
// caller-visible fixed-size samples.
#include <cstdint>
#include <functional>
#include <string>

#include "vigil_telemetry.h"

namespace vigil::hal::dds {

struct SampleHandlers {
  std::function<void(const vigil_telemetry_PlannerStatus&)> status;
  std::function<void(const vigil_telemetry_Event&)> event;
  std::function<void(const vigil_telemetry_PlannedTrajectory&)> plan;
  std::function<void(const vigil_telemetry_VehicleState&)> states;
};

class TelemetrySubscriber {
 public:
  TelemetrySubscriber() = default;
  TelemetrySubscriber(const TelemetrySubscriber&) = delete;
  TelemetrySubscriber& operator=(const TelemetrySubscriber&) = delete;
  ~TelemetrySubscriber();

  // False with Cyclone's reason when the domain cannot be joined.
  bool start(std::uint32_t domain, std::string& error);
  // Waits up to timeout_ms for data, then hands every available sample to
  // the handlers, oldest first per topic. Returns the samples taken, or a
  // negative DDS return code.
  int poll(int timeout_ms, const SampleHandlers& handlers);
  // Status writers matched now (publishers on the domain).
  int publishers() const;

 private:
  std::int32_t participant_ = 0;
  std::int32_t reader_[4] = {0, 0, 0, 0};
  std::int32_t waitset_ = 0;
};

}  // namespace vigil::hal::dds
