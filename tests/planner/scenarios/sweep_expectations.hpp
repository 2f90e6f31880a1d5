#pragma once
// The T_adv sweeps of scenarios.md with what each solve must return, and a
// measure of how defensively the ego plans.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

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

// A solve that claims success must have met the constraints.
template <typename Stats>
void expect_status(const Stats& st, SolveStatus want) {
  EXPECT_EQ(planner::to_string(st.status), std::string(planner::to_string(want)))
      << "iterations " << st.iterations << ", outer " << st.outer_iterations << ", max violation "
      << st.max_violation << " (row " << st.worst_row << ", step " << st.worst_step << ")";
  if (st.status == SolveStatus::converged) {
    EXPECT_STREQ(planner::to_string(st.stop), "converged");
    EXPECT_LE(st.max_violation, 1e-3);
    // The convergence test passed on the last step, which may be relaxed
    // down to the default floor of 1/8 (SolverOptions::polish_step_floor).
    EXPECT_LT(st.last_change, 1e-3);
    EXPECT_GE(st.last_step_scale, 0.125);
    EXPECT_LE(st.last_step_scale, 1.0);
  }
  if (st.status == SolveStatus::infeasible) {
    EXPECT_GT(st.max_violation, 1e-3);
  }
}

// The worst row of the returned plan over steps 1..K, computed here from
// math.md §5 and §2's state layout (x, y, theta, v, then a car's phi), not by
// the planner's constraint code: the solver's own max_violation is what its
// status was judged on, so checking the status against it could not fail.
template <typename Spec, typename WS>
double plan_violation_by_math_md(const Spec& spec, const WS& ws) {
  using P = typename Spec::P;
  using planner::RowKind;
  double worst = -1e300;
  for (int k = 1; k <= P::K; ++k) {
    const auto& x = ws.solution.x[k];
    for (int r = 0; r < spec.num_rows; ++r) {
      const auto& row = spec.rows[r];
      const int o = P::state_offset[row.owner];
      const Eigen::Vector2d p(x(o), x(o + 1));
      double c = 0;
      switch (row.kind) {
        case RowKind::proximity: {
          const int q = P::state_offset[row.other];
          c = row.bound - std::hypot(x(o) - x(q), x(o + 1) - x(q + 1));
          break;
        }
        case RowKind::lane: {
          const auto& lane = spec.lanes[row.owner];
          double d = 1e300;
          for (int s = 0; s + 1 < lane.count; ++s) {
            const Eigen::Vector2d a = lane.points[s], ab = lane.points[s + 1] - a;
            const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            d = std::min(d, (p - a - t * ab).norm());
          }
          c = d - row.bound;
          break;
        }
        case RowKind::speed_min:
          c = row.bound - x(o + 3);
          break;
        case RowKind::speed_max:
          c = x(o + 3) - row.bound;
          break;
        case RowKind::steer_min:
          c = -row.bound - x(o + 4);
          break;
        case RowKind::steer_max:
          c = x(o + 4) - row.bound;
          break;
      }
      worst = std::max(worst, c);
    }
  }
  return worst;
}

// expect_status, with the plan's violation recomputed independently: it must
// be the one the solver reports, and it is what the status is judged on.
template <typename Spec, typename WS>
void expect_plan_status(const Spec& spec, const WS& ws, SolveStatus want) {
  expect_status(ws.stats, want);
  const double v = plan_violation_by_math_md(spec, ws);
  EXPECT_NEAR(v, ws.stats.max_violation, 1e-9);
  if (ws.stats.status == SolveStatus::converged) {
    EXPECT_LE(v, 1e-3);
  }
  if (ws.stats.status == SolveStatus::infeasible) {
    EXPECT_GT(v, 1e-3);
  }
}

}  // namespace vigil::test
