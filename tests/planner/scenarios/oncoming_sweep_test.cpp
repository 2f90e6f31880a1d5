// scenarios.md §1 at every sweep T_adv {0, 2.5, 5} s, K = 150.
//
// Truth of each point: at T_adv = 0 the ego can pass 5 m clear (it swerves
// out, as in the paper). At 5 s the imagined adversary reaches the ego's y
// while still adversarial, and the lanes leave at most 4.0 - 1.0 = 3 m of
// lateral gap, so the ego's proximity row cannot hold: "infeasible" is the
// only honest answer, and the solver gives it (the violated row's penalty
// reaches its cap). At 2.5 s the truth is undetermined: at its cap of
// 10 m/s the adversary covers 25 m of the 30 m gap within its window, an
// ego that brakes at once still rolls ~2 m, and while the adversary presses
// in the lanes leave at most 3 m of lateral gap. Whether the equilibrium
// adversary (its jerk costs 50) gets that close decides it. The solver ends
// "infeasible" (max violation 1.00). The disabled test states the result
// that a feasible equilibrium would require.
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "sweep_expectations.hpp"

namespace {

using namespace vigil::planner;
using Spec = scenario::OncomingSpec<double, 150>;
using Solver = IlqSolver<Spec>;

static Spec g_spec;  // the game of the last solve_at

const Solver::Stats& solve_at(double t_adv_s, Solver::WS& ws) {
  Spec& spec = g_spec;
  spec = scenario::oncoming<double, 150>(steps_before(t_adv_s, 0.1));
  return Solver::solve(spec, ws, SolverOptions<double>{});
}

TEST(OncomingSweep, TAdv0ConvergesAndPassesFiveMetresClear) {
  static Solver::WS ws;
  solve_at(0.0, ws);
  vigil::test::expect_plan_status(g_spec, ws, SolveStatus::converged);
  vigil::test::expect_finite<Spec>(ws);
  EXPECT_GE(vigil::test::min_separation_m<Spec>(ws), 5.0 - 1e-3);
}

TEST(OncomingSweep, DISABLED_TAdv2p5ConvergesFeasible) {
  static Solver::WS ws;
  solve_at(2.5, ws);
  vigil::test::expect_plan_status(g_spec, ws, SolveStatus::converged);
}

// What the solver guarantees at 2.5 s: an honest status and a finite plan.
// Which rows that plan keeps is not among it: the ego's own rows held on
// one build and its steering row broke by 0.39 rad on another whose LQ step
// differs by 1e-14 (issue 2's notes). The firmware checks them before it
// executes such a plan (conduct_is_sane, benign_clearance.hpp).
TEST(OncomingSweep, TAdv2p5EndsUnconvergedWithAFinitePlan) {
  static Solver::WS ws;
  const auto& st = solve_at(2.5, ws);
  EXPECT_TRUE(st.status == SolveStatus::infeasible || st.status == SolveStatus::max_iterations)
      << to_string(st.status);
  EXPECT_GT(st.max_violation, SolverOptions<double>().tol_constraint);
  vigil::test::expect_finite<Spec>(ws);
}

TEST(OncomingSweep, TAdv5IsInfeasible) {
  static Solver::WS ws;
  solve_at(5.0, ws);
  vigil::test::expect_plan_status(g_spec, ws, SolveStatus::infeasible);
}

// The defensive response where the games have equilibria: the longer the
// ego imagines the other car hostile, the earlier it swerves out of its way
// (the paper's Fig. 2). Measured: offset at 2 s 1.684, 1.693, 1.919 and
// 2.538 m right of x0's 1.5 m at T_adv 0, 0.5, 1 and 1.5 s. Converged plans
// do not depend on rounding (two LQ steps differing by 1e-14 give the same
// plans to 1e-14); the infeasible points' plans do (the ego's progress at
// T_adv = 5 s was 6.8 m on one and 46.7 m on the other), so no order is
// asserted there, only that they are finite.
TEST(OncomingSweep, EgoSwervesEarlierAsTAdvGrows) {
  static Solver::WS ws;
  double last = -1e300;
  for (double t : {0.0, 0.5, 1.0, 1.5}) {
    solve_at(t, ws);
    vigil::test::expect_plan_status(g_spec, ws, SolveStatus::converged);
    const double offset_m = ws.solution.x[20](0);
    EXPECT_GT(offset_m, last) << "T_adv " << t << " s";
    last = offset_m;
  }
  for (double t : {2.5, 5.0}) {
    EXPECT_NE(solve_at(t, ws).status, SolveStatus::invalid_input);
    vigil::test::expect_finite<Spec>(ws);
  }
}

}  // namespace
