#include "hal/posix/posix_clock.hpp"

#include <cerrno>
#include <ctime>

namespace vigil::hal::posix {
namespace {

long long monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace

PosixClock::PosixClock() : origin_ns_(monotonic_ns()) {}

Micros PosixClock::now_us() const { return Micros((monotonic_ns() - origin_ns_) / 1000); }

void PosixClock::sleep_until_us(Micros t_us) {
  const long long target_ns = origin_ns_ + static_cast<long long>(t_us) * 1000;
  timespec ts{};
  ts.tv_sec = target_ns / 1000000000LL;
  ts.tv_nsec = target_ns % 1000000000LL;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace vigil::hal::posix
