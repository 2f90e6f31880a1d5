// How the ILQ iteration guards its steps and its warm starts:
// - a step may raise the worst constraint violation only to
//   max(v + step_violation_slack, step_violation_factor * v);
// - a warm strategy whose rollout from the new x_0 leaves the trust region
//   around its plan is dropped for a cold start;
// - a solve that finds no step it may take ends at once, and says so;
// - shift_solution's new tail steps are the coasting they say they are.
#include <gtest/gtest.h>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"
#include "solver_checks.hpp"

namespace vigil::planner {
namespace {

using Spec = scenario::OncomingSpec<double, 150>;
using Solver = IlqSolver<Spec>;
constexpr int K = Spec::P::K;

// Oncoming at T_adv = 1 s (a benchmark point of scenarios.md). Without the
// ceiling, the multiplier update that raises the proximity penalty to 1e4
// throws the ego's steering 0.8 rad past its stop within the 5 m trust
// region, and the solve never recovers ("infeasible" at 3e-2 after 269
// iterations). With it, the solve converges.
TEST(StepControl, ViolationCeilingLetsOncomingAtTAdv1Converge) {
  static Solver::WS ws;
  const Spec spec = scenario::oncoming<double, 150>(steps_before(1.0, 0.1));
  SolverOptions<double> opt;
  const auto& st = Solver::solve(spec, ws, opt);
  EXPECT_EQ(st.status, SolveStatus::converged);
  EXPECT_LE(st.max_violation, opt.tol_constraint);

  opt.step_violation_slack = 0.0;  // off
  const auto& off = Solver::solve(spec, ws, opt);
  EXPECT_NE(off.status, SolveStatus::converged)
      << "the ungated iteration converges here now: this test no longer shows the ceiling's use";
  EXPECT_GT(off.max_violation, opt.tol_constraint);
}

// A warm start whose x_0 is 20 m from where its plan starts cannot be
// followed: the solve is the cold solve from that x_0, to the bit.
TEST(StepControl, WarmStrategyThatCannotBeFollowedIsDroppedForAColdStart) {
  static Solver::WS warm, cold;
  Spec spec = scenario::oncoming<double, 150>(0);
  const SolverOptions<double> opt;
  ASSERT_EQ(Solver::solve(spec, warm, opt).status, SolveStatus::converged);
  shift_solution(spec, warm, 1);
  spec.x0 = warm.solution.x[0];
  spec.x0(1) -= 20.0;  // ego p_y, m
  const auto& st = Solver::resolve(spec, warm, opt);
  EXPECT_TRUE(st.warm_started);
  EXPECT_TRUE(st.warm_dropped);
  const auto& ref = Solver::solve(spec, cold, opt);
  EXPECT_FALSE(ref.warm_dropped);
  EXPECT_EQ(st.status, ref.status);
  EXPECT_EQ(st.iterations, ref.iterations);
  for (int k = 0; k <= K; ++k) ASSERT_EQ(warm.solution.x[k], cold.solution.x[k]) << "k " << k;

  // The plan's own next state is followed: the warm start is kept.
  shift_solution(spec, warm, 1);
  spec.x0 = warm.solution.x[0];
  const auto& kept = Solver::resolve(spec, warm, opt);
  EXPECT_FALSE(kept.warm_dropped);
  EXPECT_EQ(kept.status, SolveStatus::converged);
}

// A solve that finds no step it may take ends there, long before its
// budget, and says why (StopReason::stalled), with the status its rows
// give. A solve that its budget ends says that instead.
TEST(StepControl, NoStepInsideTheTrustRegionEndsStalledBeforeTheBudget) {
  static Solver::WS ws;
  const Spec spec = scenario::oncoming<double, 150>(steps_before(1.0, 0.1));
  SolverOptions<double> opt;
  opt.trust_radius = 1e-6;  // m: no LQ step from the cold start fits, even halved and damped
  const auto& st = Solver::solve(spec, ws, opt);
  EXPECT_STREQ(to_string(st.stop), "stalled");
  EXPECT_LT(st.iterations, opt.max_iterations);
  EXPECT_EQ(st.status, st.max_violation > opt.tol_constraint ? SolveStatus::infeasible
                                                             : SolveStatus::max_iterations)
      << to_string(st.status) << ", violation " << st.max_violation;

  SolverOptions<double> short_budget;
  short_budget.max_iterations = 3;
  const auto& cut = Solver::solve(spec, ws, short_budget);
  EXPECT_EQ(cut.status, SolveStatus::max_iterations);
  EXPECT_STREQ(to_string(cut.stop), "iteration_budget");
  EXPECT_EQ(cut.iterations, 3);
}

TEST(StepControl, ShiftedTailCoasts) {
  static Solver::WS ws;
  Spec spec = scenario::oncoming<double, 150>(0);
  ASSERT_EQ(Solver::solve(spec, ws, SolverOptions<double>{}).status, SolveStatus::converged);
  const Spec::P::State x_last = ws.solution.x[K];
  constexpr int s = 3;
  shift_solution(spec, ws, s);
  EXPECT_EQ(ws.solution.x[K - s], x_last);
  for (int k = K - s; k < K; ++k) {
    EXPECT_TRUE(ws.solution.u[k].isZero());
    EXPECT_TRUE(ws.gain[k].isZero());
    Spec::P::State next;
    joint_step(spec, ws.solution.x[k], ws.solution.u[k], next,
               static_cast<LinearModel<Spec::P>*>(nullptr));
    EXPECT_EQ(ws.solution.x[k + 1], next) << "k " << k;
  }
  // The cars keep moving (3 m/s north and south), so the tail is not x_K held.
  EXPECT_GT(std::abs(ws.solution.x[K](1) - x_last(1)), 0.5);
}

}  // namespace
}  // namespace vigil::planner
