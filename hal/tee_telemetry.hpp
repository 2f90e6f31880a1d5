#pragma once
// Hands every frame to two sinks (a run's own record and the DDS link). A
// frame either refused counts as dropped; the link is the second sink's, and
// the frames lost behind either sink add up.
#include "hal/telemetry.hpp"

namespace vigil::hal {

class TeeTelemetry final : public TelemetrySink {
 public:
  TeeTelemetry(TelemetrySink& first, TelemetrySink& second) : a_(first), b_(second) {}
  bool publish(const StatusFrame& f) override { return both(a_.publish(f), b_.publish(f)); }
  bool publish(const EventFrame& f) override { return both(a_.publish(f), b_.publish(f)); }
  bool publish(const TrajectoryFrame& f) override { return both(a_.publish(f), b_.publish(f)); }
  bool publish(const StatesFrame& f) override { return both(a_.publish(f), b_.publish(f)); }
  bool link_up() const override { return b_.link_up(); }
  // Without this the default (0) hid the link's lost frames from the loop,
  // and SIL's statuses and summary.json said telemetry_lost 0 regardless.
  std::uint64_t frames_lost() const override { return a_.frames_lost() + b_.frames_lost(); }

 private:
  static bool both(bool x, bool y) { return x && y; }  // both already ran
  TelemetrySink& a_;
  TelemetrySink& b_;
};

}  // namespace vigil::hal
