#pragma once
// Keeps the last Capacity status frames and events (oldest overwritten);
// refuse() makes every publish fail, as a link that is down.
#include <array>

#include "hal/telemetry.hpp"

namespace vigil::hal::fake {

template <typename Frame, int Capacity>
struct LastN {
  std::array<Frame, Capacity> frames{};
  unsigned total = 0;
  void push(const Frame& f) { frames[total++ % Capacity] = f; }
  int size() const { return total < unsigned(Capacity) ? int(total) : Capacity; }
  // i = 0 is the newest.
  const Frame& newest(int i = 0) const { return frames[(total - 1 - unsigned(i)) % Capacity]; }
};

template <int Capacity = 64>
class RingTelemetry final : public TelemetrySink {
 public:
  bool publish(const StatusFrame& frame) override {
    if (down) return false;
    status.push(frame);
    return true;
  }
  bool publish(const EventFrame& frame) override {
    if (down) return false;
    events.push(frame);
    return true;
  }
  LastN<StatusFrame, Capacity> status;
  LastN<EventFrame, Capacity> events;
  bool down = false;
};

}  // namespace vigil::hal::fake
