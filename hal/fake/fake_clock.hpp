#pragma once
// A clock that moves only when told: sleep_until jumps, and each now_us()
// may add a scripted cost so a test can make solves "take" time.
#include "hal/clock.hpp"

namespace vigil::hal::fake {

class FakeClock final : public Clock {
 public:
  Micros now_us() const override {
    const Micros t = now_;
    now_ += per_read_us_;
    return t;
  }
  void sleep_until_us(Micros t_us) override {
    if (t_us > now_) now_ = t_us;
  }
  void advance_us(Micros d_us) { now_ += d_us; }
  void set_cost_per_read_us(Micros d_us) { per_read_us_ = d_us; }

 private:
  mutable Micros now_ = 0;
  Micros per_read_us_ = 0;
};

}  // namespace vigil::hal::fake
