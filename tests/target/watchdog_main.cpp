// The CMSDK watchdog on QEMU mps2-an500, chosen by the command line:
//   hang  kick every 20 ms for 200 ms, then stop in spin_without_kicking():
//         the 50 ms watchdog's NMI must end the run ("watchdog expired",
//         exit code 99) and report a pc inside that function
//   kick  kick every 20 ms for 1 s: it must never fire (exit code 0), and
//         its control register must then hold INTEN and RESEN (read here,
//         not through the driver: a hung NMI must reset the chip)
#include <cstdint>
#include <cstring>

#include "hal/baremetal/cmsdk_watchdog.hpp"
#include "hal/baremetal/scs_registers.hpp"
#include "hal/baremetal/semihosting.hpp"
#include "hal/baremetal/systick_clock.hpp"

// A loop that never kicks. Its own function, never inlined, with a C name,
// so the test finds its address range with nm (tests/support/pc_in_function.sh).
extern "C" [[noreturn, gnu::noinline]] void spin_without_kicking() {
  for (;;) asm volatile("" ::: "memory");
}

int main(int argc, char** argv) {
  using namespace vigil::hal;
  if (argc < 2) return 2;
  const bool hang = std::strcmp(argv[1], "hang") == 0;
  if (!hang && std::strcmp(argv[1], "kick") != 0) return 2;
  baremetal::SysTickClock clock;
  baremetal::CmsdkWatchdog watchdog(50000);
  const Micros kick_for_us = hang ? 200000 : 1000000;
  Micros t = clock.now_us();
  const Micros end = t + kick_for_us;
  for (; t < end; t += 20000) {
    watchdog.kick();
    clock.sleep_until_us(t + 20000);
  }
  baremetal::semihosting::write0(hang ? "watchdog: kicked for 200 ms, now hanging\n"
                                      : "watchdog: kicked for 1 s, never fired\n");
  if (!hang) {
    constexpr std::uintptr_t kWdogControl = 0x40008008;  // Arm DDI 0479, 3.9
    const bool int_and_reset = (vigil::hal::baremetal::scs::reg(kWdogControl) & 3u) == 3u;
    baremetal::semihosting::write0(int_and_reset ? "watchdog: INTEN and RESEN set\n"
                                                 : "watchdog: not armed to reset\n");
    return 0;
  }
  spin_without_kicking();
}
