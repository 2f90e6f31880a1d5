#pragma once
// The T_adv sweeps of scenarios.md with what each solve must return, and a
// measure of how defensively the ego plans.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "../solver/solver_checks.hpp"
#include "planner/solver/ilq_solver.hpp"

namespace vigil::test {

using planner::SolveStatus;

// Ego progress along its lane over the horizon (m): a defensive ego that
// yields gives it up, one that hurries past gains it.
template <typename Spec, typename WS>
double ego_progress_m(const WS& ws) {
  constexpr int K = Spec::P::K;
  return ws.solution.x[K](1) - ws.solution.x[0](1);
}

template <typename Spec, typename WS>
double min_separation_m(const WS& ws) {
  using P = typename Spec::P;
  double d = 1e300;
  for (int k = 0; k <= P::K; ++k)
    for (int j = 1; j < P::N; ++j) {
      const int o = P::state_offset[j];
      d = std::min(d, std::hypot(ws.solution.x[k](0) - ws.solution.x[k](o),
                                 ws.solution.x[k](1) - ws.solution.x[k](o + 1)));
    }
  return d;
}

template <typename Spec, typename WS>
void expect_finite(const WS& ws) {
  for (int k = 0; k <= Spec::P::K; ++k)
    ASSERT_TRUE(ws.solution.x[k].allFinite()) << "x[" << k << "]";
  for (int k = 0; k < Spec::P::K; ++k) {
    ASSERT_TRUE(ws.solution.u[k].allFinite()) << "u[" << k << "]";
    ASSERT_TRUE(ws.gain[k].allFinite()) << "P[" << k << "]";
  }
}

// A solve that claims success must have met the constraints, and passed
// the convergence test of the tol_x it was given.
template <typename Stats>
void expect_status(const Stats& st, SolveStatus want, double tol_x = 1e-3) {
  EXPECT_EQ(planner::to_string(st.status), std::string(planner::to_string(want)))
      << "iterations " << st.iterations << ", outer " << st.outer_iterations << ", max violation "
      << st.max_violation << " (row " << st.worst_row << ", step " << st.worst_step << ")";
  if (st.status == SolveStatus::converged) {
    EXPECT_STREQ(planner::to_string(st.stop), "converged");
    EXPECT_LE(st.max_violation, 1e-3);
    // The convergence test passed on the last step, which may be relaxed
    // down to the default floor of 1/8 (SolverOptions::polish_step_floor).
    EXPECT_LT(st.last_change, tol_x);
    EXPECT_GE(st.last_step_scale, 0.125);
    EXPECT_LE(st.last_step_scale, 1.0);
  }
  if (st.status == SolveStatus::infeasible) {
    EXPECT_GT(st.max_violation, 1e-3);
  }
}

// expect_status, with the plan's violation recomputed independently: it must
// be the one the solver reports, and it is what the status is judged on.
template <typename Spec, typename WS>
void expect_plan_status(const Spec& spec, const WS& ws, SolveStatus want, double tol_x = 1e-3) {
  expect_status(ws.stats, want, tol_x);
  const double v = planner::test::plan_violation_by_math_md(spec, ws);
  EXPECT_NEAR(v, ws.stats.max_violation, 1e-9);
  if (ws.stats.status == SolveStatus::converged) {
    EXPECT_LE(v, 1e-3);
  }
  if (ws.stats.status == SolveStatus::infeasible) {
    EXPECT_GT(v, 1e-3);
  }
}

}  // namespace vigil::test
