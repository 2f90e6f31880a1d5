// vigil-m7-smoke: the Cortex-M7 toolchain end to end on QEMU. Console
// text, a SysTick clock that only moves forward, double-precision math on
// the FPU through fixed-size Eigen (the planner's kind), a software
// watchdog and the painted stack. Exit code 0 only if every check passed.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>

#include "hal/baremetal/semihosting_console.hpp"
#include "hal/baremetal/stack_usage.hpp"
#include "hal/baremetal/systick_clock.hpp"
#include "hal/software_watchdog.hpp"

namespace {

using vigil::hal::Micros;
using vigil::hal::SoftwareWatchdog;
using vigil::hal::baremetal::SemihostingConsole;
using vigil::hal::baremetal::SysTickClock;

// "<label><value><unit>\n" without printf, whose newlib version needs a heap.
void report(SemihostingConsole& console, const char* label, std::uint64_t value, const char* unit) {
  char digits[24];
  char* p = digits + sizeof(digits);
  *--p = '\0';
  do {
    *--p = char('0' + value % 10);
    value /= 10;
  } while (value != 0);
  console.write(label);
  console.write(p);
  console.write(unit);
  console.write("\n");
}

bool check(SemihostingConsole& console, bool ok, const char* what) {
  console.write(ok ? "  ok    " : "  FAIL  ");
  console.write(what);
  console.write("\n");
  return ok;
}

// Exactly 2 instructions per iteration, so with -icount shift=0 (1 ns per
// instruction) n iterations take 2n ns of virtual time.
void spin_instructions(std::uint32_t iterations) {
  asm volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(iterations)
      :
      : "cc");
}

// A 6x6 SPD system in double: A = MᵀM + 6 I, solved by LLT. lazyProduct
// keeps Eigen's general product (and its malloc fallback) out.
double llt_residual() {
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Mat6 m;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) m(r, c) = 1.0 / (1.0 + r + 2.0 * c) - 0.1 * (r == c);
  const Mat6 a = m.transpose().lazyProduct(m) + 6.0 * Mat6::Identity();
  Vec6 b;
  for (int i = 0; i < 6; ++i) b(i) = 0.5 * i - 1.0;
  const Vec6 x = a.llt().solve(b);
  return (a.lazyProduct(x) - b).cwiseAbs().maxCoeff();
}

}  // namespace

int main() {
  SemihostingConsole console;
  SysTickClock clock;
  SoftwareWatchdog watchdog(clock, 1000000);
  console.write("vigil-m7-smoke: Cortex-M7 on mps2-an500\n");
  bool ok = true;

  // Many reads across several SysTick wraps: never backwards.
  const Micros start_us = clock.now_us();
  Micros previous_us = start_us;
  std::uint32_t backwards = 0;
  for (int i = 0; i < 100'000; ++i) {
    const Micros now_us = clock.now_us();
    if (now_us < previous_us) ++backwards;
    previous_us = now_us;
    if (i % 5000 == 0) watchdog.kick();
  }
  report(console, "  clock: 100000 reads over ", previous_us - start_us, " us");
  ok &= check(console, backwards == 0, "now_us never went backwards");
  ok &= check(console, previous_us - start_us > 3000, "now_us advanced across several ticks");

  // Reads across a wrap, entered at 64 phases of the read loop against the
  // counter, each with the tick interrupt masked (now_us must count the
  // pending tick) and unmasked. Without -icount, host scheduling can make
  // a window miss its wrap, so only most must cross one.
  std::uint32_t window_backwards = 0;
  std::uint32_t windows_across_a_tick = 0;
  for (std::uint32_t window = 0; window < 128; ++window) {
    const bool masked = window % 2 == 0;
    while (clock.now_us() % 1000 < 800) {
    }
    spin_instructions(1 + window / 2);
    if (masked) asm volatile("cpsid i" ::: "memory");
    const Micros window_start_us = clock.now_us();
    Micros window_last_us = window_start_us;
    while (window_last_us - window_start_us < 300) {
      const Micros now_us = clock.now_us();
      if (now_us < window_last_us) break;
      window_last_us = now_us;
    }
    if (masked) asm volatile("cpsie i" ::: "memory");
    const Micros after_us = clock.now_us();
    if (window_last_us - window_start_us < 300 || after_us < window_last_us) ++window_backwards;
    if (window_last_us / 1000 > window_start_us / 1000) ++windows_across_a_tick;
  }
  report(console, "  windows across a tick: ", windows_across_a_tick, " of 128");
  ok &= check(console, window_backwards == 0 && windows_across_a_tick >= 100,
              "now_us stays monotonic across wraps, half with the tick interrupt masked");

  // 1e6 iterations = 2e6 instructions = 2000 us of virtual time if QEMU
  // clocks SysTick at the 25 MHz the clock assumes.
  const Micros spin_start_us = clock.now_us();
  spin_instructions(1'000'000);
  const Micros spin_us = clock.now_us() - spin_start_us;
  report(console, "  2e6 instructions took ", spin_us, " us (2000 expected under -icount shift=0)");
  ok &= check(console, spin_us > 1950 && spin_us < 2050, "SysTick runs at 25 MHz of virtual time");

  const Micros wake_target_us = clock.now_us() + 2500;
  clock.sleep_until_us(wake_target_us);
  const Micros woke_us = clock.now_us();
  report(console, "  sleep_until_us woke ", woke_us - wake_target_us, " us after its target");
  ok &= check(console, woke_us >= wake_target_us && woke_us < wake_target_us + 100,
              "sleep_until_us returns at its target");

  watchdog.kick();
  report(console, "  watchdog: longest gap between kicks ", watchdog.longest_gap_us(), " us");
  ok &= check(console, watchdog.kicks() == 21 && watchdog.longest_gap_us() > 0,
              "watchdog counted kicks and gaps");

  const double residual = llt_residual();
  ok &= check(console, residual < 1e-12, "6x6 double LLT solve, residual below 1e-12");

  const std::size_t used = vigil_stack_used_bytes();
  report(console, "  stack used ", used, " bytes");
  report(console, "  stack size ", vigil_stack_size_bytes(), " bytes");
  ok &= check(console, used > 0 && used < vigil_stack_size_bytes(), "stack painted and measured");

  console.write(ok ? "vigil-m7-smoke: PASS\n" : "vigil-m7-smoke: FAIL\n");
  return ok ? 0 : 1;
}
