#pragma once
// The Arm CMSDK APB watchdog (mps2-an500: at 0x40008000, clocked at 25 MHz,
// its interrupt wired to NMI). The first kick starts it, so INIT's solve,
// which has no deadline, runs before it; from then on a loop that stops
// kicking for timeout_us ends the run: the NMI, through the start-up code's
// fault entry (hal/baremetal/fault_report.hpp), prints
// "vigil: fault: watchdog expired (the loop stopped kicking it) pc=0x..."
// with the pc the loop hung at, and exits with the fault code (99).
// The first kick sets RESEN with INTEN: should the NMI itself hang (on a
// board with no debugger attached its semihosting calls fault), the second
// expiry resets the chip.
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/watchdog.hpp"

namespace vigil::hal::baremetal {

class CmsdkWatchdog final : public Watchdog {
 public:
  explicit CmsdkWatchdog(Micros timeout_us, std::uint32_t clock_hz = 25'000'000);
  void kick() override;
  unsigned kicks() const { return kicks_; }

 private:
  std::uint32_t load_;
  unsigned kicks_ = 0;
};

}  // namespace vigil::hal::baremetal
