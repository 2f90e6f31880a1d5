// scenarios.md §2 at every sweep T_adv {0, 0.5, 1} s, K = 150.
//
// All three points are feasible: the ego can keep 6 m from the pedestrian
// and the left-turner by moving to the edge of its lane and adjusting speed,
// and the solver converges at each.
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/intersection.hpp"
#include "sweep_expectations.hpp"

namespace {

using namespace vigil::planner;
using Spec = scenario::IntersectionSpec<double, 150>;
using Solver = IlqSolver<Spec>;

static Spec g_spec;  // the game of the last solve_at
const double kTolX = scenario::solver_options<Spec>().tol_x;  // the game's own (5e-3)

const Solver::Stats& solve_at(double t_adv_s, Solver::WS& ws) {
  Spec& spec = g_spec;
  spec = scenario::intersection<double, 150>(steps_before(t_adv_s, 0.1));
  return Solver::solve(spec, ws, scenario::solver_options<Spec>());
}

TEST(IntersectionSweep, TAdv0ConvergesKeepingSixMetres) {
  static Solver::WS ws;
  solve_at(0.0, ws);
  vigil::test::expect_plan_status(g_spec, ws, SolveStatus::converged, kTolX);
  vigil::test::expect_finite<Spec>(ws);
  EXPECT_GE(vigil::test::min_separation_m<Spec>(ws), 6.0 - 1e-3);
}

TEST(IntersectionSweep, TAdv0p5ConvergesKeepingSixMetres) {
  static Solver::WS ws;
  solve_at(0.5, ws);
  vigil::test::expect_plan_status(g_spec, ws, SolveStatus::converged, kTolX);
  vigil::test::expect_finite<Spec>(ws);
  EXPECT_GE(vigil::test::min_separation_m<Spec>(ws), 6.0 - 1e-3);
}

TEST(IntersectionSweep, TAdv1ConvergesKeepingSixMetres) {
  static Solver::WS ws;
  solve_at(1.0, ws);
  vigil::test::expect_plan_status(g_spec, ws, SolveStatus::converged, kTolX);
  vigil::test::expect_finite<Spec>(ws);
  EXPECT_GE(vigil::test::min_separation_m<Spec>(ws), 6.0 - 1e-3);
}

// Between the sweep's three points too: every T_adv from 0 to 1.5 s in
// steps of 0.1 s converges cold. Before the constraint margin
// (SolverOptions::constraint_backoff) 5 of these 16 ended `infeasible` at
// 1-5e-3, so the three sweep points were among the lucky ones.
TEST(IntersectionSweep, EveryTenthOfASecondUpTo1p5Converges) {
  static Solver::WS ws;
  for (int tenths = 0; tenths <= 15; ++tenths) {
    const double t = 0.1 * tenths;
    const auto& st = solve_at(t, ws);
    EXPECT_EQ(st.status, SolveStatus::converged)
        << "T_adv " << t << " s: " << to_string(st.status) << ", violation " << st.max_violation;
    EXPECT_GE(vigil::test::min_separation_m<Spec>(ws), 6.0 - 1e-3) << "T_adv " << t << " s";
  }
}

// The paper: with a longer adversarial window the ego accelerates to clear
// the conflict zone sooner. Every point's plan is within 1e-3 of feasible.
TEST(IntersectionSweep, EgoHurriesMoreAsTAdvGrows) {
  static Solver::WS ws;
  double last = -1e300;
  for (double t : {0.0, 0.5, 1.0}) {
    const auto& st = solve_at(t, ws);
    EXPECT_LE(st.max_violation, 1e-3) << "T_adv " << t << " s";
    vigil::test::expect_finite<Spec>(ws);
    const double progress = vigil::test::ego_progress_m<Spec>(ws);
    EXPECT_GT(progress, last) << "T_adv " << t << " s";
    last = progress;
  }
}

}  // namespace
