#pragma once
// Constraint bookkeeping along a trajectory: worst violation, and the
// augmented-Lagrangian multiplier and penalty updates (math.md §5).
#include <algorithm>
#include <limits>

#include "planner/constraints/constraint_rows.hpp"
#include "planner/solver/options.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::planner {

template <typename Scalar>
struct Violation {
  Scalar max = Scalar(0);
  int row = -1;
  int step = -1;
};

// Max of c over rows and steps k0..K; per-row maxima into row_max when given.
template <typename Spec, typename RowArray>
Violation<typename Spec::Scalar> max_violation(const Spec& spec,
                                               const Trajectory<typename Spec::P>& traj, int k0,
                                               RowArray* row_max) {
  using Scalar = typename Spec::Scalar;
  Violation<Scalar> v;
  v.max = -std::numeric_limits<Scalar>::infinity();
  if (row_max) row_max->fill(-std::numeric_limits<Scalar>::infinity());
  for (int k = k0; k <= Spec::P::K; ++k)
    for (int r = 0; r < spec.num_rows; ++r) {
      const Scalar c = constraint_value(spec, spec.rows[r], traj.x[k]).value;
      if (row_max) (*row_max)[r] = std::max((*row_max)[r], c);
      if (c > v.max) v = {c, r, k};
    }
  if (spec.num_rows == 0) v.max = Scalar(0);
  return v;
}

// lambda <- max(0, lambda + mu (c + ws.backoff)) at every step; mu grows (to the cap) only
// for rows whose worst violation did not shrink enough since the last update.
template <typename Spec, typename WS>
void update_multipliers(const Spec& spec, WS& ws, const SolverOptions<typename Spec::Scalar>& opt,
                        const std::array<typename Spec::Scalar, Spec::kMaxRows>& row_now) {
  using Scalar = typename Spec::Scalar;
  for (int k = 1; k <= Spec::P::K; ++k)
    for (int r = 0; r < spec.num_rows; ++r) {
      const Scalar c = constraint_value(spec, spec.rows[r], ws.solution.x[k]).value + ws.backoff;
      ws.lambda[k][r] = std::max(Scalar(0), ws.lambda[k][r] + ws.mu[r] * c);
    }
  for (int r = 0; r < spec.num_rows; ++r) {
    const Scalar before = ws.row_violation[r], now = row_now[r];
    if (now > opt.tol_constraint && !(now <= opt.violation_shrink * before))
      ws.mu[r] = std::min(opt.mu_max, ws.mu[r] * opt.mu_growth);
    ws.row_violation[r] = now;
  }
}

}  // namespace vigil::planner
