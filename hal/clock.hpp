#pragma once
// Monotonic time for the planner loop (architecture.md: the loop never waits
// on anything but its clock). Ticks are microseconds since the clock started.
#include <cstdint>

namespace vigil::hal {

using Micros = std::uint64_t;

class Clock {
 public:
  virtual Micros now_us() const = 0;
  // Returns at or after t_us (at once when t_us is past). Simulated clocks
  // jump; real ones block.
  virtual void sleep_until_us(Micros t_us) = 0;

 protected:
  ~Clock() = default;
};

}  // namespace vigil::hal
