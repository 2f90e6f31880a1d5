#pragma once
#include <array>
#include <limits>

#include "planner/core/status.hpp"

namespace vigil::planner {

// What one solve did. The merit history is bounded at compile time; entries
// past MaxMerit are counted in merit_dropped, never written.
template <typename Scalar, int N, int MaxMerit = 64>
struct SolveStats {
  static constexpr int kMaxMerit = MaxMerit;
  SolveStatus status = SolveStatus::invalid_input;
  InputError input_error = InputError::none;
  int iterations = 0;         // ILQ iterations, summed over outer iterations
  int outer_iterations = 0;   // augmented-Lagrangian multiplier updates
  int backtracks = 0;         // feed-forward halvings to stay inside the trust region
  int damping_increases = 0;  // Levenberg-Marquardt increases of the control Hessians
  int regularised_steps = 0;  // LQ steps whose S needed a diagonal shift
  bool warm_started = false;
  bool warm_dropped = false;  // the warm strategy's rollout left the trust region: solved cold
  bool predicted = false;     // the first step was the unregularised predictor (predictor_step)
  StopReason stop = StopReason::none;  // what ended the iteration
  // Max over rows and steps 1..K of c (<= 0 feasible); infinite when the
  // solve returned no plan.
  Scalar max_violation = std::numeric_limits<Scalar>::infinity();
  int worst_row = -1;
  int worst_step = -1;
  // The squared feedback first-order residual at the returned plan;
  // infinite when none was measured there (no plan, or the plan is the
  // start). Nothing in the stats is ever NaN.
  Scalar merit = std::numeric_limits<Scalar>::infinity();
  // The last accepted step: its largest state change (m, rad, m/s) and its
  // feed-forward scale eta. `converged` means last_change < tol_x, and
  // while polishing eta may be as small as 1/8, so the full step
  // (last_change / last_step_scale) can be 8 times tol_x. Both 0 when the
  // solve took no step.
  Scalar last_change = Scalar(0);
  Scalar last_step_scale = Scalar(0);
  std::array<Scalar, N> cost{};  // J_i, game cost only
  std::array<Scalar, MaxMerit> merit_history{};
  int merit_count = 0;
  int merit_dropped = 0;

  void push_merit(Scalar v) {
    if (merit_count < MaxMerit)
      merit_history[merit_count++] = v;
    else
      ++merit_dropped;
  }
};

}  // namespace vigil::planner
