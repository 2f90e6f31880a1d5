#pragma once
// A solve's outcome as the telemetry frame carries it: one octet each on the
// wire (vigil_telemetry.idl). The HAL names the codes itself so that a
// backend or the monitor reads them without reaching into planner/; the
// firmware, which sees both, pins them to planner::SolveStatus and
// planner::StopReason at compile time (firmware/solve_codes.hpp). A byte
// from the wire may be anything, so to_string answers "unknown" for a code
// it does not know.
#include <cstdint>

namespace vigil::hal {

enum class SolveCode : std::uint8_t {
  converged,
  infeasible,
  max_iterations,
  deadline,
  diverged,
  invalid_input,
};
constexpr int kSolveCodes = int(SolveCode::invalid_input) + 1;

enum class StopCode : std::uint8_t {
  none,
  converged,
  iteration_budget,
  stalled,
  penalty_cap,
  outer_budget,
  deadline,
  diverged,
};
constexpr int kStopCodes = int(StopCode::diverged) + 1;

constexpr const char* to_string(SolveCode c) {
  constexpr const char* names[kSolveCodes] = {"converged", "infeasible", "max_iterations",
                                              "deadline",  "diverged",   "invalid_input"};
  return std::uint8_t(c) < kSolveCodes ? names[std::uint8_t(c)] : "unknown";
}

constexpr const char* to_string(StopCode c) {
  constexpr const char* names[kStopCodes] = {"none",     "converged",   "iteration_budget",
                                             "stalled",  "penalty_cap", "outer_budget",
                                             "deadline", "diverged"};
  return std::uint8_t(c) < kStopCodes ? names[std::uint8_t(c)] : "unknown";
}

}  // namespace vigil::hal
