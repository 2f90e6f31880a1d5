#pragma once
// A sensor stand-in: the test sets what the next read returns (or that it
// fails), and may stamp states with the clock's time on each read.
#include "hal/clock.hpp"
#include "hal/vehicle_state.hpp"

namespace vigil::hal::fake {

class ScriptedStates final : public VehicleStateSource {
 public:
  explicit ScriptedStates(const Clock* stamp_with = nullptr) : clock_(stamp_with) {}
  bool read(VehicleStates& out) override {
    ++reads;
    if (fail) return false;
    if (clock_ != nullptr)
      for (int i = 0; i < next.count; ++i) next.agent[i].stamp_us = clock_->now_us();
    out = next;
    return true;
  }
  VehicleStates next{};
  bool fail = false;
  unsigned reads = 0;

 private:
  const Clock* clock_;
};

}  // namespace vigil::hal::fake
