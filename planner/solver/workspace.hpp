#pragma once
// All memory of one solver instance (style.md: one Workspace, sized at
// compile time). The returned solution and the warm start both live here.
#include <Eigen/Core>
#include <array>

#include "planner/lq/lq_game.hpp"
#include "planner/solver/solve_stats.hpp"

namespace vigil::planner {

template <typename P>
struct Trajectory {
  std::array<typename P::State, P::K + 1> x;  // x[0] = x_0
  std::array<typename P::Control, P::K> u;
};

// A strategy (plan and gains) that may be handed to a caller.
template <typename P>
bool strategy_is_finite(const Trajectory<P>& traj, const std::array<Gain<P>, P::K>& gain) {
  for (int k = 0; k <= P::K; ++k)
    if (!traj.x[k].allFinite()) return false;
  for (int k = 0; k < P::K; ++k)
    if (!traj.u[k].allFinite() || !gain[k].allFinite()) return false;
  return true;
}

template <typename Spec, int MaxMerit = 64>
struct Workspace {
  using P = typename Spec::P;
  using Scalar = typename P::Scalar;
  static constexpr int K = P::K;
  static constexpr int kRows = Spec::kMaxRows;

  // The solution: the operating point and its feedback strategy
  // gamma_k(z) = u_k - P_k (z - x_k).
  Trajectory<P> solution;
  std::array<Gain<P>, K> gain;
  std::array<typename P::Control, K> alpha;  // feed-forward of the last LQ step

  Trajectory<P> candidate;  // line-search trial
  Trajectory<P> best;       // least-violating iterate seen
  std::array<Gain<P>, K> best_gain;
  Scalar best_violation = Scalar(0);
  Scalar best_merit = Scalar(0);  // SolveStats::merit at `best`

  std::array<std::array<Scalar, kRows>, K + 1> lambda;  // multipliers, one per row and step
  std::array<Scalar, kRows> mu;                         // penalty, one per row
  std::array<Scalar, kRows> row_violation;              // max over steps, last outer iteration

  // Backward-pass scratch: value functions and first-order sensitivities.
  ValueFunctions<P> value;
  // lambda_i = dJ_i/dx under everyone's feedback, for the merit.
  std::array<Eigen::Matrix<Scalar, P::n, 1>, P::N> sensitivity;
  QuadraticModel<P> quad;
  LinearModel<P> lin;
  // RK4 stage partials of the last rollout, which the sweep after it
  // linearises at (when stages_match_solution): the sweep then skips the
  // stages' trig, ~15 % of an iteration. Only with records_stages(spec).
  std::array<typename P::StagePartials, K> stages;
  bool stages_match_solution = false;

  Scalar damping = Scalar(0);  // Levenberg-Marquardt term on R_ii, adapted per iteration
  Scalar backoff = Scalar(0);  // margin the penalties aim inside every bound, this solve
  // False for the sweep of a predictor step (IlqSolver::predicts): the
  // spec's numerical regularisation is left out of that LQ model. State,
  // not a sweep argument: a constant argument made GCC clone the whole
  // sweep (+4.4 KB of M7 .text, 5 % slower re-solves there).
  bool regularise = true;
  SolveStats<Scalar, P::N, MaxMerit> stats;
  bool has_solution = false;  // a solution exists to warm-start from
};

}  // namespace vigil::planner
