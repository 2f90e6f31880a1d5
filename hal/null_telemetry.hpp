#pragma once
// A telemetry sink with no link behind it: accepts and counts.
#include "hal/telemetry.hpp"

namespace vigil::hal {

class NullTelemetry final : public TelemetrySink {
 public:
  bool publish(const StatusFrame&) override { return ++status_count, true; }
  bool publish(const EventFrame&) override { return ++event_count, true; }
  unsigned status_count = 0;
  unsigned event_count = 0;
};

}  // namespace vigil::hal
