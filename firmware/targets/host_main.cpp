// vigil-firmware-host: the planner loop on the posix HAL (real time) against
// the built-in kinematic plant, oncoming scenario, closed loop. The same
// source is the aarch64 Linux target.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "firmware/targets/oncoming_run.hpp"
#include "hal/dds/telemetry_link.hpp"
#include "hal/posix/posix_clock.hpp"
#include "hal/posix/stdout_console.hpp"
#include "hal/posix/timer_watchdog.hpp"
#include "hal/software_watchdog.hpp"
#include "hal/tee_watchdog.hpp"
#include "planner/prebuilt/kernels.hpp"

namespace {

vigil::firmware::OncomingRun<double, 150> g_run;  // all loop memory, static

void usage() {
  std::fprintf(stderr,
               "usage: vigil-firmware-host [--cycles N] [--t-adv SECONDS] [--budget-ms MS]\n"
               "                           [--watchdog-ms MS] [--telemetry [--domain N]]\n"
               "  runs the oncoming game closed-loop at 10 Hz replanning, 100 Hz commands;\n"
               "  --watchdog-ms: a loop that goes this long without a kick is ended\n"
               "    (exit 99; default two replan periods, 200 ms)\n"
               "  --telemetry publishes status, events, plans and states over DDS\n");
}

bool parse_number(const char* text, double lo, double hi, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && out >= lo && out <= hi;
}

}  // namespace

int main(int argc, char** argv) {
  vigil::firmware::RunOptions opt;
  vigil::firmware::LoopConfig cfg;
  bool telemetry = false;
  long domain = -1;
  long watchdog_ms = 0;  // 0: two replan periods
  for (int a = 1; a < argc; ++a) {
    double v = 0;
    const bool has_value = a + 1 < argc;
    if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) {
      usage();
      return 0;
    }
    if (std::strcmp(argv[a], "--telemetry") == 0) {
      telemetry = true;
      continue;
    }
    if (std::strcmp(argv[a], "--domain") == 0 && has_value &&
        parse_number(argv[a + 1], 0, 4e9, v) && v == double(long(v))) {
      domain = long(v);
    } else if (std::strcmp(argv[a], "--cycles") == 0 && has_value &&
               parse_number(argv[a + 1], 1, 1e6, v) && v == double(int(v))) {
      // A count: 2.5 would otherwise run 2 cycles without a word.
      opt.cycles = int(v);
    } else if (std::strcmp(argv[a], "--t-adv") == 0 && has_value &&
               parse_number(argv[a + 1], 0, 15, v)) {
      opt.t_adv_s = v;
    } else if (std::strcmp(argv[a], "--budget-ms") == 0 && has_value &&
               parse_number(argv[a + 1], 0.001, 1e4, v)) {
      cfg.solve_budget_us = vigil::hal::Micros(v * 1000);
    } else if (std::strcmp(argv[a], "--watchdog-ms") == 0 && has_value &&
               parse_number(argv[a + 1], 1, 6e4, v) && v == double(long(v))) {
      watchdog_ms = long(v);
    } else {
      std::fprintf(stderr, "vigil-firmware-host: bad argument '%s'%s\n", argv[a],
                   has_value ? "" : " (or its value is missing)");
      usage();
      return 2;
    }
    ++a;
  }
  vigil::hal::posix::PosixClock clock;
  // Two replan periods by default, as on the M7: a cycle starts at most
  // ~100.6 ms after the last. Under an emulator (qemu-aarch64, ~25x slower)
  // gaps reach ~130 ms, so its tests give more. The timer ends a run whose
  // loop stops kicking it; the software watchdog measures the gaps for the
  // last line.
  const vigil::hal::Micros watchdog_us =
      watchdog_ms > 0 ? vigil::hal::Micros(watchdog_ms) * 1000 : 2 * cfg.replan_period_us;
  vigil::hal::posix::TimerWatchdog ending;
  if (!ending.open(watchdog_us)) {
    std::fprintf(stderr, "vigil-firmware-host: %s\n", ending.error());
    return 2;
  }
  vigil::hal::SoftwareWatchdog gaps(clock, watchdog_us);
  vigil::hal::TeeWatchdog watchdog(ending, gaps);
  vigil::hal::dds::TelemetryLink link;
  if (telemetry && !link.open("vigil-firmware-host", domain)) return 2;
  vigil::hal::posix::StdoutConsole console;
  const int code = g_run.run(clock, watchdog, link.sink(), console, opt, cfg);
  // Flushing the link to its subscribers may take longer than the timeout.
  if (!ending.stop()) {
    std::fprintf(stderr, "vigil-firmware-host: %s\n", ending.error());
    return 2;
  }
  link.close(g_run.loop().counters());
  std::printf("watchdog kicks=%u longest_gap_ms=%.1f expiries=%u\n", gaps.kicks(),
              double(gaps.longest_gap_us()) * 1e-3, gaps.expiries());
  return code;
}
