// vigil-firmware-m7.elf: the planner loop, the bare-metal HAL (SysTick
// clock, semihosting console) and the built-in kinematic plant on a
// Cortex-M7 (QEMU mps2-an500). Runs the oncoming game closed loop and
// prints the same result line as vigil-firmware-host, which ctest compares.
#include "firmware/targets/oncoming_run.hpp"
#include "hal/baremetal/cmsdk_watchdog.hpp"
#include "hal/baremetal/semihosting.hpp"
#include "hal/baremetal/semihosting_console.hpp"
#include "hal/baremetal/stack_usage.hpp"
#include "hal/baremetal/systick_clock.hpp"
#include "hal/null_telemetry.hpp"
#include "hal/software_watchdog.hpp"
#include "hal/tee_watchdog.hpp"

namespace {

vigil::firmware::OncomingRun<double, 150> g_run;  // all loop memory, in .bss

// Semihosting command line "[cycles] [budget_ms]"; QEMU puts the image
// name first. Missing numbers keep the defaults; anything else is refused
// (`bad` holds the offending word), as the host firmware refuses it.
struct Arguments {
  int cycles = 60;
  int budget_ms = 0;  // 0: the loop's default
  bool ok = true;
  char bad[24] = "";
};

Arguments arguments_from_command_line() {
  Arguments out;
  char text[96];
  const int n = vigil::hal::baremetal::semihosting::command_line(text, sizeof text);
  constexpr int kMaxDigits = 6;  // up to 999,999 cycles or ms: no overflow
  int found = 0;
  bool image_name = true;
  for (int i = 0; i < n;) {
    while (i < n && text[i] == ' ') ++i;
    if (i == n) break;
    const int start = i;
    int v = 0, digits = 0;
    for (; i < n && text[i] >= '0' && text[i] <= '9'; ++i, ++digits)
      if (digits < kMaxDigits) v = v * 10 + (text[i] - '0');
    const bool number = digits > 0 && digits <= kMaxDigits && (i == n || text[i] == ' ') && v > 0;
    while (i < n && text[i] != ' ') ++i;
    if (image_name) {
      image_name = false;
      continue;
    }
    if (!number || found == 2) {
      out.ok = false;
      const int len = i - start < int(sizeof out.bad) - 1 ? i - start : int(sizeof out.bad) - 1;
      for (int c = 0; c < len; ++c) out.bad[c] = text[start + c];
      out.bad[len] = '\0';
      return out;
    }
    (found++ == 0 ? out.cycles : out.budget_ms) = v;
  }
  return out;
}

}  // namespace

int main() {
  using namespace vigil;
  hal::baremetal::SysTickClock clock;
  hal::baremetal::SemihostingConsole console;
  // Two replan periods: a cycle starts at most 100.6 ms after the last.
  constexpr hal::Micros kWatchdogUs = 200000;
  // The board's watchdog ends a run whose loop stops kicking it; the
  // software one measures the gaps for the last line.
  hal::baremetal::CmsdkWatchdog board(kWatchdogUs);
  hal::SoftwareWatchdog gaps(clock, kWatchdogUs);
  hal::TeeWatchdog watchdog(board, gaps);
  hal::NullTelemetry telemetry;
  const Arguments args = arguments_from_command_line();
  if (!args.ok) {
    firmware::TextLine line;
    line.str("vigil-firmware-m7: bad argument '")
        .str(args.bad)
        .str("': expected [cycles] [budget_ms], whole numbers from 1 to 999999\n");
    console.write(line.c_str());
    return 2;
  }
  firmware::RunOptions opt;
  opt.cycles = args.cycles;
  firmware::LoopConfig cfg;
  if (args.budget_ms > 0) cfg.solve_budget_us = hal::Micros(args.budget_ms) * 1000;
  {
    firmware::TextLine line;
    line.str("vigil-firmware-m7: oncoming, K=150, double; loop object ")
        .integer(long(sizeof(g_run)))
        .str(" B (solver workspace ")
        .integer(long(sizeof(planner::IlqSolver<firmware::OncomingRun<double, 150>::Spec>::WS)))
        .str(" B), cycles ")
        .integer(opt.cycles)
        .str(", solve budget ")
        .integer(long(cfg.solve_budget_us / 1000))
        .str(" ms");
    console.write(line.str("\n").c_str());
  }
  const int code = g_run.run(clock, watchdog, telemetry, console, opt, cfg);
  firmware::TextLine line;
  line.str("stack used ").integer(long(vigil_stack_used_bytes())).str(" of ");
  line.integer(long(vigil_stack_size_bytes())).str(" B; watchdog kicks ").integer(gaps.kicks());
  line.str(" longest gap ").fixed(double(gaps.longest_gap_us()) * 1e-3, 1).str(" ms");
  console.write(line.str("\n").c_str());
  return code;
}
