// The Linux targets' timer watchdog (hal/posix), chosen by the command line
// as tests/target/watchdog_main.cpp chooses for the M7's board watchdog:
//   hang   kick every 20 ms for 200 ms, then spin: the 50 ms watchdog must
//          end the run ("watchdog expired", exit code 99)
//   kick   kick every 20 ms for 1 s: it must never fire (exit code 0)
//   twice  a second watchdog in the process must be refused (exit code 2)
#include <cstdio>
#include <cstring>

#include "hal/posix/posix_clock.hpp"
#include "hal/posix/timer_watchdog.hpp"

int main(int argc, char** argv) {
  using namespace vigil::hal;
  if (argc < 2) return 2;
  const bool hang = std::strcmp(argv[1], "hang") == 0;
  const bool twice = std::strcmp(argv[1], "twice") == 0;
  if (!hang && !twice && std::strcmp(argv[1], "kick") != 0) return 2;
  constexpr Micros kTimeoutUs = 50000;
  posix::TimerWatchdog watchdog;
  if (!watchdog.open(kTimeoutUs)) {
    std::fprintf(stderr, "%s\n", watchdog.error());
    return 2;
  }
  if (twice) {
    posix::TimerWatchdog second;
    if (second.open(kTimeoutUs)) return 1;
    std::fprintf(stderr, "%s\n", second.error());
    return 2;
  }
  posix::PosixClock clock;
  const Micros kick_for_us = hang ? 200000 : 1000000;
  Micros t = clock.now_us();
  const Micros end = t + kick_for_us;
  for (; t < end; t += 20000) {
    watchdog.kick();
    clock.sleep_until_us(t + 20000);
  }
  // Flushed now: the watchdog's _exit will not flush stdio for us.
  std::fputs(hang ? "watchdog: kicked for 200 ms, now hanging\n"
                  : "watchdog: kicked for 1 s, never fired\n",
             stdout);
  std::fflush(stdout);
  if (!hang) return 0;
  for (;;) asm volatile("" ::: "memory");  // a loop that never kicks
}
