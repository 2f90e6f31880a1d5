#pragma once
#include <cstdint>

namespace vigil::planner {

// Why a solve ended. Only `converged` means "constraints met and the
// convergence test passed" (solution-format.md).
enum class SolveStatus : std::uint8_t {
  converged,
  infeasible,      // constraints could not be met; least-violating iterate returned
  max_iterations,  // iteration budget spent before convergence
  deadline,        // the caller's deadline expired; best iterate so far returned
  diverged,        // a rollout or merit became non-finite or unbounded
  invalid_input,   // the problem was rejected before solving; see InputError
};

// What ended the iteration; the status says what the returned plan is.
// max_iterations, for one, follows a spent budget, a stall, or an augmented
// Lagrangian that gave up while an earlier iterate met every row.
enum class StopReason : std::uint8_t {
  none,              // not solved (invalid_input)
  converged,         // the convergence test passed
  iteration_budget,  // SolverOptions::max_iterations spent
  stalled,           // no step within the trust region and the violation ceiling, twice
  penalty_cap,       // a row still broken with its penalty at mu_max
  outer_budget,      // SolverOptions::max_outer_iterations multiplier updates spent
  deadline,          // the caller's deadline expired
  diverged,          // a rollout or the LQ step became non-finite
};
constexpr int kStopReasons = int(StopReason::diverged) + 1;

// What was wrong with a rejected problem (status invalid_input), or a
// note on an accepted one.
enum class InputError : std::uint8_t {
  none,
  non_finite_state,  // NaN or Inf in x_0
  bad_lane,          // fewer than 2 points, a zero-length segment, or non-finite
  bad_window,        // adversarial window outside [0, K] steps or reversed
  bad_parameter,     // dt, wheelbase, weight or bound out of range
  // A note on an accepted game, never a rejection: x_0 already violates a
  // constraint. Violations count from step 1, so a plan that is back inside
  // every bound by then may still be converged; one that is not is never
  // max_iterations but infeasible.
  initial_state_violates
};

constexpr const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::converged:
      return "converged";
    case SolveStatus::infeasible:
      return "infeasible";
    case SolveStatus::max_iterations:
      return "max_iterations";
    case SolveStatus::deadline:
      return "deadline";
    case SolveStatus::diverged:
      return "diverged";
    case SolveStatus::invalid_input:
      return "invalid_input";
  }
  return "unknown";
}

constexpr const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::none:
      return "none";
    case StopReason::converged:
      return "converged";
    case StopReason::iteration_budget:
      return "iteration_budget";
    case StopReason::stalled:
      return "stalled";
    case StopReason::penalty_cap:
      return "penalty_cap";
    case StopReason::outer_budget:
      return "outer_budget";
    case StopReason::deadline:
      return "deadline";
    case StopReason::diverged:
      return "diverged";
  }
  return "unknown";
}

constexpr const char* to_string(InputError e) {
  switch (e) {
    case InputError::none:
      return "none";
    case InputError::non_finite_state:
      return "non_finite_state";
    case InputError::bad_lane:
      return "bad_lane";
    case InputError::bad_window:
      return "bad_window";
    case InputError::bad_parameter:
      return "bad_parameter";
    case InputError::initial_state_violates:
      return "initial_state_violates";
  }
  return "unknown";
}

}  // namespace vigil::planner
