#pragma once
// A watchdog without hardware: it records kicks and the longest gap between
// them, so a run can report whether the loop ever starved it.
#include "hal/clock.hpp"
#include "hal/watchdog.hpp"

namespace vigil::hal {

class SoftwareWatchdog final : public Watchdog {
 public:
  SoftwareWatchdog(const Clock& clock, Micros timeout_us)
      : clock_(clock), timeout_us_(timeout_us) {}

  void kick() override {
    const Micros now = clock_.now_us();
    if (kicks_ > 0 && now - last_us_ > longest_gap_us_) longest_gap_us_ = now - last_us_;
    if (kicks_ > 0 && now - last_us_ > timeout_us_) ++expiries_;
    last_us_ = now;
    ++kicks_;
  }

  unsigned kicks() const { return kicks_; }
  unsigned expiries() const { return expiries_; }  // gaps longer than the timeout
  Micros longest_gap_us() const { return longest_gap_us_; }

 private:
  const Clock& clock_;
  Micros timeout_us_;
  Micros last_us_ = 0;
  Micros longest_gap_us_ = 0;
  unsigned kicks_ = 0;
  unsigned expiries_ = 0;
};

}  // namespace vigil::hal
