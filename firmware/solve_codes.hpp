#pragma once
// The planner's outcome in the telemetry's words (hal/solve_codes.hpp). The
// two vocabularies are written twice, once per room, so they are pinned
// here: every code must carry the planner enumerator's number and name, or
// the firmware does not build.
#include "hal/solve_codes.hpp"
#include "planner/core/status.hpp"

namespace vigil::firmware {

namespace detail {
constexpr bool same_name(const char* a, const char* b) {
  for (; *a != '\0' || *b != '\0'; ++a, ++b)
    if (*a != *b) return false;
  return true;
}

template <typename Planner, typename Hal, int Count>
constexpr bool same_codes() {
  for (int c = 0; c < Count; ++c)
    if (!same_name(planner::to_string(Planner(c)), hal::to_string(Hal(c)))) return false;
  // One past the end: the planner has no enumerator the HAL cannot name.
  return same_name(planner::to_string(Planner(Count)), "unknown");
}
}  // namespace detail

static_assert(detail::same_codes<planner::SolveStatus, hal::SolveCode, hal::kSolveCodes>(),
              "hal::SolveCode must number and name planner::SolveStatus's outcomes alike");
static_assert(detail::same_codes<planner::StopReason, hal::StopCode, hal::kStopCodes>(),
              "hal::StopCode must number and name planner::StopReason's reasons alike");
static_assert(hal::kStopCodes == planner::kStopReasons);

constexpr hal::SolveCode solve_code(planner::SolveStatus s) { return hal::SolveCode(s); }
constexpr hal::StopCode stop_code(planner::StopReason r) { return hal::StopCode(r); }

}  // namespace vigil::firmware
