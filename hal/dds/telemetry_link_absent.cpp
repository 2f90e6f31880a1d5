// The telemetry link of a build without Cyclone DDS: --telemetry is refused.
#include <cstdio>

#include "hal/dds/telemetry_link.hpp"

namespace vigil::hal::dds {

struct TelemetryLink::Impl {};

TelemetryLink::~TelemetryLink() = default;

bool TelemetryLink::available() { return false; }

bool TelemetryLink::open(const char* program, long) {
  std::fprintf(stderr,
               "%s: --telemetry needs the Cyclone DDS link, which this build does not have "
               "(Debian: cyclonedds-dev; cross builds never have it)\n",
               program);
  return false;
}

TelemetrySink& TelemetryLink::sink() { return none_; }

void TelemetryLink::wait_drained(int) {}

void TelemetryLink::close(const LoopCounters&) {}

}  // namespace vigil::hal::dds
