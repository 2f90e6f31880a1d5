#include "hal/baremetal/systick_clock.hpp"

#include "hal/baremetal/scs_registers.hpp"

namespace vigil::hal::baremetal {
namespace {

constexpr std::uint32_t kTickHz = 1000;
constexpr Micros kUsPerTick = 1'000'000 / kTickHz;

// The one piece of mutable global state: an interrupt handler has no other
// way to reach its counter. Written only by SysTick_Handler.
volatile std::uint64_t g_elapsed_ticks = 0;

std::uint64_t read_ticks() { return g_elapsed_ticks; }

}  // namespace

SysTickClock::SysTickClock(std::uint32_t cpu_hz) : reload_(cpu_hz / kTickHz - 1) {
  using namespace scs;
  reg(kSystCsr) = 0;
  g_elapsed_ticks = 0;
  reg(kSystRvr) = reload_ & kSystMaxReload;
  reg(kSystCvr) = 0;  // any write clears the counter: the first tick is a whole one
  reg(kShpr3) = (reg(kShpr3) & 0x00FFFFFFu) | (0xF0u << 24);  // lowest priority: faults preempt it
  reg(kSystCsr) = kSystCsrEnable | kSystCsrTickInt | kSystCsrProcessorClock;
}

Micros SysTickClock::now_us() const {
  using namespace scs;
  for (;;) {
    const std::uint64_t ticks = read_ticks();
    const std::uint32_t count = reg(kSystCvr);
    // A wrap whose interrupt has not run yet (masked, or about to be
    // taken) is a tick the counter does not hold yet. Reading the down-
    // counter again after seeing it pending gives a value from after the
    // wrap; without that, a wrap between the two reads would jump ahead.
    const bool wrap_pending = (reg(kIcsr) & kIcsrPendStSet) != 0;
    const std::uint32_t count_after = reg(kSystCvr);
    // A torn 64-bit read or a tick counted meanwhile: read again.
    if (read_ticks() != ticks) continue;
    const std::uint32_t down = wrap_pending ? count_after : count;
    // Without the pending bit a 0 is ambiguous: QEMU shows it both before
    // it pends the tick (time has passed the wrap) and for one counter
    // cycle after the handler ran. It never lasts: read again.
    if (down == 0 && !wrap_pending) continue;
    // The tick happens as the counter reaches 0, the reload a cycle later.
    const std::uint64_t whole = wrap_pending ? ticks + 1 : ticks;
    const std::uint32_t period = reload_ + 1;
    const std::uint32_t since_tick = down == 0 || down > reload_ ? 0 : period - down;
    // 32-bit: since_tick * 1000 fits for any core below 4.29 GHz, and a
    // 64-bit division would be a library call on every read.
    return whole * kUsPerTick + since_tick * std::uint32_t(kUsPerTick) / period;
  }
}

void SysTickClock::sleep_until_us(Micros t_us) {
  for (;;) {
    const Micros now = now_us();
    if (now >= t_us) return;
    // Only the tick interrupt is enabled, so WFI returns at the next tick.
    if (t_us - now > kUsPerTick) asm volatile("wfi" ::: "memory");
  }
}

}  // namespace vigil::hal::baremetal

extern "C" void SysTick_Handler() {
  vigil::hal::baremetal::g_elapsed_ticks = vigil::hal::baremetal::g_elapsed_ticks + 1;
}
