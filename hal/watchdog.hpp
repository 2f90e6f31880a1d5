#pragma once
// Kicked once per planner cycle; a backend that misses kicks resets or
// reports, depending on the target.
namespace vigil::hal {

class Watchdog {
 public:
  virtual void kick() = 0;

 protected:
  ~Watchdog() = default;
};

}  // namespace vigil::hal
