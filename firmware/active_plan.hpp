#pragma once
// The strategy being executed: a copy of one solve's operating point, gains,
// multipliers and penalties, anchored at the time of its x_0. The solver's workspace
// is rewritten by every solve; this copy is what commands are computed from
// until the next usable plan is released.
#include <array>
#include <cstddef>

#include "hal/clock.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::firmware {

template <typename Spec>
struct ActivePlan {
  using P = typename Spec::P;
  using Scalar = typename P::Scalar;
  static constexpr int K = P::K;

  planner::Trajectory<P> traj;
  std::array<planner::Gain<P>, K> gain;
  std::array<std::array<Scalar, Spec::kMaxRows>, K + 1> lambda;
  std::array<Scalar, Spec::kMaxRows> mu;  // the penalties lambda was reached with
  hal::Micros t0_us = 0;                  // when x_0 was measured
  bool valid = false;
  bool infeasible = false;  // executed, but flagged: constraints were not met
  Scalar max_violation = Scalar(0);

  template <typename WS>
  void take(const WS& ws, hal::Micros t0, bool flagged) {
    traj = ws.solution;
    gain = ws.gain;
    lambda = ws.lambda;
    mu = ws.mu;
    t0_us = t0;
    valid = true;
    infeasible = flagged;
    max_violation = ws.stats.max_violation;
  }

  // Puts this plan back into a workspace whose last solve was unusable, so
  // the next solve warm-starts from what is being executed, with the
  // penalties that went with it rather than those the failed solve grew.
  template <typename WS>
  void restore(WS& ws) const {
    ws.solution = traj;
    ws.gain = gain;
    ws.lambda = lambda;
    ws.mu = mu;
    ws.has_solution = true;
  }

  // Whole planner steps since x_0 (negative before it).
  long long steps_at(hal::Micros t_us, hal::Micros step_us) const {
    return t_us >= t0_us ? (long long)((t_us - t0_us) / step_us) : -1;
  }
};

// x_ref(t), linear between the plan's knots. False outside its horizon.
template <typename Spec>
bool reference_at(const ActivePlan<Spec>& plan, hal::Micros t_us, hal::Micros step_us,
                  typename Spec::P::State& x_ref) {
  using Scalar = typename Spec::Scalar;
  const long long k = plan.steps_at(t_us, step_us);
  if (!plan.valid || k < 0 || k >= Spec::P::K) return false;
  const Scalar frac =
      Scalar(double((t_us - plan.t0_us) - hal::Micros(k) * step_us) / double(step_us));
  x_ref = plan.traj.x[k] + frac * (plan.traj.x[k + 1] - plan.traj.x[k]);
  return true;
}

// u = u_k - P_k (z - x_ref(t)), u_k held over the step (the planner's
// zero-order hold). t must lie inside the horizon (reference_at).
template <typename Spec>
typename Spec::P::Control feedback_law(const ActivePlan<Spec>& plan, hal::Micros t_us,
                                       hal::Micros step_us, const typename Spec::P::State& z,
                                       const typename Spec::P::State& x_ref) {
  const auto k = std::size_t(plan.steps_at(t_us, step_us));
  return plan.traj.u[k] - plan.gain[k].lazyProduct(z - x_ref);
}

}  // namespace vigil::firmware
