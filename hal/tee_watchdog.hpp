#pragma once
// Kicks two watchdogs as one: a target's own, which ends a run whose loop
// stops kicking, and the software one, which measures the gaps for the
// run's last line.
#include "hal/watchdog.hpp"

namespace vigil::hal {

class TeeWatchdog final : public Watchdog {
 public:
  TeeWatchdog(Watchdog& first, Watchdog& second) : a_(first), b_(second) {}
  void kick() override {
    a_.kick();
    b_.kick();
  }

 private:
  Watchdog& a_;
  Watchdog& b_;
};

}  // namespace vigil::hal
