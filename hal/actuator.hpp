#pragma once
// The ego's command. The planner's inputs are steering rate and jerk; the
// planned steering angle and acceleration at the same instant ride along
// for low-level controllers that track those instead.
#include "hal/clock.hpp"

namespace vigil::hal {

struct Command {
  Micros stamp_us = 0;
  double steer_rate_rad_s = 0;  // omega
  double jerk_m_s3 = 0;         // j
  double steer_rad = 0;         // phi the plan expects now
  double accel_m_s2 = 0;        // a the plan expects now
  bool safe_stop = false;       // minimal-risk manoeuvre in progress
};

class ActuatorSink {
 public:
  virtual void write(const Command& command) = 0;

 protected:
  ~ActuatorSink() = default;
};

}  // namespace vigil::hal
