#pragma once
// The Linux targets' watchdog (host and aarch64 ECU): a per-process POSIX
// timer on CLOCK_MONOTONIC that every kick re-arms. The first kick arms it,
// so INIT's solve, which has no deadline, runs before it, as on the M7.
// When it expires, its SIGALRM handler writes "vigil: fault: watchdog
// expired (the loop stopped kicking it)" to stderr and ends the process with
// hal::kFaultExitCode (99), whatever the loop's thread is stuck in, which
// the software watchdog, a measurement, cannot.
//
// The process's SIGALRM belongs to it while it is open, so there is one per
// process; open() refuses when another handler already has the signal.
#include <signal.h>
#include <time.h>

#include "hal/clock.hpp"
#include "hal/watchdog.hpp"

namespace vigil::hal::posix {

class TimerWatchdog final : public Watchdog {
 public:
  TimerWatchdog() = default;
  TimerWatchdog(const TimerWatchdog&) = delete;
  TimerWatchdog& operator=(const TimerWatchdog&) = delete;
  // Deletes the timer and gives SIGALRM its former action back.
  ~TimerWatchdog();

  // Installs the handler and creates the timer, not yet armed. The
  // constructor cannot fail, so this does: false, with error() naming the
  // call and the reason, and the caller does not start the loop.
  bool open(Micros timeout_us);
  const char* error() const { return error_; }

  // Re-arms the timer for timeout_us from now (one system call, no heap).
  // A kick that cannot arm it would leave the loop unwatched, so it ends
  // the run as an expiry would, with a fault line naming the reason.
  void kick() override;
  // Disarms it: the loop has ended, and what follows (flushing telemetry,
  // the last lines) is no cycle to be watched. False, with error(), when
  // the kernel refuses.
  bool stop();

  unsigned kicks() const { return kicks_; }

 private:
  bool fail(const char* what, int errno_value);  // errno_value 0: no call failed

  timer_t timer_{};
  itimerspec armed_{};
  struct sigaction former_ {};
  bool open_ = false;
  unsigned kicks_ = 0;
  char error_[160] = "not opened";
};

}  // namespace vigil::hal::posix
