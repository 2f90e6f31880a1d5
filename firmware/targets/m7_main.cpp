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
// name first. Missing or malformed numbers keep the defaults.
struct Arguments {
  int cycles = 60;
  int budget_ms = 0;  // 0: the loop's default
};

Arguments arguments_from_command_line() {
  Arguments out;
  char text[96];
  const int n = vigil::hal::baremetal::semihosting::command_line(text, sizeof text);
  int numbers[2] = {0, 0}, found = 0;
  for (int i = 0; i < n && found < 2;) {
    while (i < n && text[i] == ' ') ++i;
    int v = 0, digits = 0;
    for (; i < n && text[i] >= '0' && text[i] <= '9'; ++i, ++digits) v = v * 10 + (text[i] - '0');
    if (digits > 0 && (i == n || text[i] == ' ')) numbers[found++] = v;
    while (i < n && text[i] != ' ') ++i;
  }
  if (found >= 1 && numbers[0] > 0) out.cycles = numbers[0];
  if (found >= 2 && numbers[1] > 0) out.budget_ms = numbers[1];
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
