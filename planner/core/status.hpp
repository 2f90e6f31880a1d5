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

// What was wrong with a rejected problem (status invalid_input), or a
// note on an accepted one.
enum class InputError : std::uint8_t {
  none,
  non_finite_state,       // NaN or Inf in x_0
  bad_lane,               // fewer than 2 points, a zero-length segment, or non-finite
  bad_window,             // adversarial window outside [0, K] steps or reversed
  bad_parameter,          // dt, wheelbase, weight or bound out of range
  initial_state_violates  // x_0 already violates a constraint: status can only be infeasible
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
