#include "hal/posix/timer_watchdog.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "hal/fault.hpp"

namespace vigil::hal::posix {
namespace {

constexpr int kSignal = SIGALRM;
// How the M7's watchdog line begins, so one pattern finds either target's.
constexpr char kExpiredLine[] = "vigil: fault: watchdog expired (the loop stopped kicking it)\n";

// Runs on whichever thread the kernel picks, maybe in the middle of
// malloc or printf: only write(2) and _exit(2), which are async-signal-safe,
// and a constant line, so nothing is formatted or flushed here.
extern "C" void watchdog_expired(int) {
  if (write(STDERR_FILENO, kExpiredLine, sizeof kExpiredLine - 1) < 0) {
  }
  _exit(kFaultExitCode);
}

void write_stderr(const char* text) {
  if (write(STDERR_FILENO, text, std::strlen(text)) < 0) {
  }
}

}  // namespace

bool TimerWatchdog::fail(const char* what, int errno_value) {
  if (errno_value == 0)
    std::snprintf(error_, sizeof error_, "watchdog: %s", what);
  else
    std::snprintf(error_, sizeof error_, "watchdog: %s failed: %s", what,
                  std::strerror(errno_value));
  return false;
}

bool TimerWatchdog::open(Micros timeout_us) {
  if (open_) return fail("already open", 0);
  if (timeout_us == 0) return fail("a timeout of 0 us would never arm the timer", 0);
  armed_.it_value.tv_sec = time_t(timeout_us / 1'000'000);
  armed_.it_value.tv_nsec = long(timeout_us % 1'000'000) * 1000;
  armed_.it_interval = {};  // one shot: only a missing kick lets it run out

  struct sigaction current {};
  if (sigaction(kSignal, nullptr, &current) != 0) return fail("sigaction(SIGALRM) query", errno);
  const bool taken = (current.sa_flags & SA_SIGINFO) != 0 ||
                     (current.sa_handler != SIG_DFL && current.sa_handler != SIG_IGN);
  if (taken) return fail("SIGALRM already has a handler, which the watchdog would replace", 0);

  struct sigaction action {};
  action.sa_handler = watchdog_expired;
  sigfillset(&action.sa_mask);  // nothing interleaves with the last line
  if (sigaction(kSignal, &action, &former_) != 0) return fail("sigaction(SIGALRM)", errno);

  // An inherited mask that blocks SIGALRM would keep the expiry pending
  // forever; threads started after this (the DDS writer) inherit the
  // unblocked mask, and the kernel delivers to any thread that takes it.
  sigset_t alarm_only;
  sigemptyset(&alarm_only);
  sigaddset(&alarm_only, kSignal);
  const int unblocked = pthread_sigmask(SIG_UNBLOCK, &alarm_only, nullptr);
  if (unblocked != 0) {
    sigaction(kSignal, &former_, nullptr);
    return fail("pthread_sigmask(SIG_UNBLOCK, SIGALRM)", unblocked);
  }

  sigevent event{};
  event.sigev_notify = SIGEV_SIGNAL;
  event.sigev_signo = kSignal;
  if (timer_create(CLOCK_MONOTONIC, &event, &timer_) != 0) {
    const int why = errno;
    sigaction(kSignal, &former_, nullptr);
    return fail("timer_create(CLOCK_MONOTONIC, SIGEV_SIGNAL)", why);
  }
  open_ = true;
  error_[0] = '\0';
  return true;
}

void TimerWatchdog::kick() {
  if (open_ && timer_settime(timer_, 0, &armed_, nullptr) == 0) {
    ++kicks_;
    return;
  }
  write_stderr("vigil: fault: watchdog could not be armed (");
  write_stderr(open_ ? std::strerror(errno) : "kicked before open() succeeded");
  write_stderr(")\n");
  _exit(kFaultExitCode);
}

bool TimerWatchdog::stop() {
  if (!open_) return true;
  const itimerspec disarmed{};
  if (timer_settime(timer_, 0, &disarmed, nullptr) != 0)
    return fail("timer_settime (disarm)", errno);
  return true;
}

TimerWatchdog::~TimerWatchdog() {
  if (!open_) return;
  timer_delete(timer_);
  sigaction(kSignal, &former_, nullptr);
}

}  // namespace vigil::hal::posix
