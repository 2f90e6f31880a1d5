#pragma once
// Keeps the last Capacity status frames and events (oldest overwritten) and
// the newest plan and measured states; `down` makes every publish fail, as
// a link that is down.
#include <array>
#include <cstdint>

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
  bool publish(const TrajectoryFrame& frame) override {
    if (down) return false;
    last_plan = frame;
    ++plans;
    return true;
  }
  bool publish(const StatesFrame& frame) override {
    if (down) return false;
    last_states = frame;
    ++states;
    return true;
  }
  bool link_up() const override { return !down; }
  std::uint64_t frames_lost() const override { return lost; }
  LastN<StatusFrame, Capacity> status;
  LastN<EventFrame, Capacity> events;
  TrajectoryFrame last_plan{};
  StatesFrame last_states{};
  unsigned plans = 0, states = 0;
  bool down = false;
  std::uint64_t lost = 0;  // what frames_lost() says, as a link's writer would
};

}  // namespace vigil::hal::fake
