#include "hal/baremetal/cmsdk_watchdog.hpp"

#include "hal/baremetal/fault_report.hpp"
#include "hal/baremetal/scs_registers.hpp"

namespace vigil::hal::baremetal {
namespace {

// CMSDK APB watchdog registers (Arm DDI 0479, 3.9).
constexpr std::uintptr_t kBase = 0x40008000;
constexpr std::uintptr_t kLoad = kBase + 0x000;
constexpr std::uintptr_t kControl = kBase + 0x008;
constexpr std::uintptr_t kIntClr = kBase + 0x00C;
constexpr std::uintptr_t kLock = kBase + 0xC00;
constexpr std::uint32_t kControlIntEnable = 1u << 0;
constexpr std::uint32_t kControlResetEnable = 1u << 1;
constexpr std::uint32_t kUnlockKey = 0x1ACCE551;

// Every write goes between an unlock and a lock, so a stray store cannot
// feed or stop the watchdog.
template <typename Write>
void unlocked(Write&& write) {
  scs::reg(kLock) = kUnlockKey;
  write();
  scs::reg(kLock) = 0;
}

}  // namespace

CmsdkWatchdog::CmsdkWatchdog(Micros timeout_us, std::uint32_t clock_hz)
    : load_(std::uint32_t(std::uint64_t(clock_hz) * timeout_us / 1'000'000)) {
  unlocked([] { scs::reg(kControl) = 0; });
}

void CmsdkWatchdog::kick() {
  const bool first = kicks_++ == 0;
  unlocked([&] {
    if (first) {
      scs::reg(kLoad) = load_;  // loads the counter too
      // QEMU 7.2's model counts down from reset even while disabled, and
      // flags an expiry after ~172 s; cleared here so that a late first
      // kick does not enable an interrupt already pending.
      scs::reg(kIntClr) = 1;
      // The first expiry raises the NMI; the counter reloads, and a second
      // expiry with the interrupt still uncleared asserts the reset when
      // RESEN is set. The NMI never returns: it ends the run through
      // semihosting, whose BKPT faults inside the NMI (lockup) on a board
      // with no debugger attached, and a hang there would never end
      // either; RESEN makes that second expiry reset the chip. QEMU's model
      // (hw/watchdog/cmsdk-apb-watchdog.c) resets the machine at a second
      // expiry with RESEN too, but there the NMI has exited through
      // semihosting long before: a few hundred instructions (ns each under
      // -icount shift=0) against a whole timeout.
      scs::reg(kControl) = kControlIntEnable | kControlResetEnable;
    } else {
      scs::reg(kIntClr) = 1;  // any write reloads the counter
    }
  });
}

}  // namespace vigil::hal::baremetal

// The NMI is the watchdog's interrupt: the start-up code's fault entry
// reports it with the pc the loop hung at, on a fresh stack (the loop may
// have hung in a runaway recursion), and exits.
extern "C" const char* vigil_nmi_reason() noexcept {
  return "watchdog expired (the loop stopped kicking it)";
}
