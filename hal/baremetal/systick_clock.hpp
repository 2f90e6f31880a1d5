#pragma once
// Microseconds from the Cortex-M SysTick: a 1 kHz interrupt counts whole
// milliseconds and the down-counter between interrupts gives the rest.
// One instance per image (it owns the SysTick hardware); it starts counting
// from 0 when constructed.
#include <cstdint>

#include "hal/clock.hpp"

namespace vigil::hal::baremetal {

class SysTickClock final : public Clock {
 public:
  // mps2-an500's SYSCLK; QEMU drives SysTick's processor-clock source
  // from it (in virtual time, which -icount ties to instructions).
  static constexpr std::uint32_t kMps2CpuHz = 25'000'000;

  explicit SysTickClock(std::uint32_t cpu_hz = kMps2CpuHz);
  SysTickClock(const SysTickClock&) = delete;
  SysTickClock& operator=(const SysTickClock&) = delete;

  // Monotonic even when read with interrupts masked, as long as they are
  // not masked for a whole millisecond.
  Micros now_us() const override;
  // Sleeps (WFI) while more than a tick away, then spins to the microsecond.
  void sleep_until_us(Micros t_us) override;

  std::uint32_t cycles_per_tick() const { return reload_ + 1; }

 private:
  std::uint32_t reload_;
};

}  // namespace vigil::hal::baremetal
