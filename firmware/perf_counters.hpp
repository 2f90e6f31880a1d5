#pragma once
// Updates of the loop's deadline counters (hal::LoopCounters), kept in one
// place so every target accounts the same way.
#include <algorithm>
#include <cstdint>

#include "hal/telemetry.hpp"

namespace vigil::firmware {

inline std::uint32_t clamp_us(hal::Micros d) {
  return d > 0xffffffffu ? 0xffffffffu : std::uint32_t(d);
}

inline void record_solve(hal::LoopCounters& c, hal::Micros solve_us) {
  const std::uint32_t s = clamp_us(solve_us);
  c.solve_us_min = c.solves == 0 ? s : std::min(c.solve_us_min, s);
  c.solve_us_max = std::max(c.solve_us_max, s);
  c.solve_us_sum += s;
  ++c.solves;
}

inline void record_interval(hal::LoopCounters& c, hal::Micros interval_us, hal::Micros period_us) {
  const std::uint32_t i = clamp_us(interval_us);
  const bool first = c.interval_us_max == 0;
  c.interval_us_min = first ? i : std::min(c.interval_us_min, i);
  c.interval_us_max = std::max(c.interval_us_max, i);
  const hal::Micros jitter =
      interval_us > period_us ? interval_us - period_us : period_us - interval_us;
  c.jitter_us_max = std::max(c.jitter_us_max, clamp_us(jitter));
}

inline void record_command(hal::LoopCounters& c, hal::Micros lateness_us, hal::Micros period_us) {
  ++c.command_ticks;
  if (lateness_us > period_us) ++c.command_late;
  c.command_late_us_max = std::max(c.command_late_us_max, clamp_us(lateness_us));
}

inline void record_reject(hal::LoopCounters& c, hal::RejectReason r) {
  ++c.rejected_inputs;
  ++c.rejected_by_reason[int(r)];
}

inline std::uint32_t mean_solve_us(const hal::LoopCounters& c) {
  return c.solves == 0 ? 0 : std::uint32_t(c.solve_us_sum / c.solves);
}

}  // namespace vigil::firmware
