#pragma once
// CLOCK_MONOTONIC in µs since construction; sleeps to absolute times so a
// late wake-up does not push every later cycle back.
#include "hal/clock.hpp"

namespace vigil::hal::posix {

class PosixClock final : public Clock {
 public:
  PosixClock();
  Micros now_us() const override;
  void sleep_until_us(Micros t_us) override;

 private:
  long long origin_ns_;
};

}  // namespace vigil::hal::posix
