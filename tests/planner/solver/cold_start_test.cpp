// The cold start's operating point (IlqSolver::solve). ColdStart::settle,
// the default, has every player settle (wheels straightened and acceleration to zero at
// settle_rate_per_s, speed held) instead of coasting with its actuator
// states frozen: a start with the wheels turned then rolls out as a
// lane-long drift, not as a circle for the whole horizon. From either,
// cold solves from states along a moving plan (what a receding horizon
// restarts from after a failed solve) converge. ColdStart::others_keep_lanes
// has every player but the ego keep its lane at the speed it has at x_0,
// and the ego settle (the firmware's benign prediction).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "solver_checks.hpp"

namespace vigil::planner {
namespace {

using Oncoming = scenario::OncomingSpec<double, 150>;
using Intersection = scenario::IntersectionSpec<double, 150>;

// With no iterations allowed, a cold solve hands back its operating point.
template <typename Spec>
const Trajectory<typename Spec::P>& operating_point(const Spec& spec,
                                                    typename IlqSolver<Spec>::WS& ws,
                                                    double settle_rate_per_s,
                                                    ColdStart start = ColdStart::settle) {
  SolverOptions<double> opt;
  opt.cold_start = start;
  opt.max_iterations = 0;
  opt.settle_rate_per_s = settle_rate_per_s;
  IlqSolver<Spec>::solve(spec, ws, opt);
  EXPECT_TRUE(ws.has_solution);
  EXPECT_EQ(ws.stats.iterations, 0);
  return ws.solution;
}

TEST(ColdStart, EveryCarStraightensItsWheelsAndHoldsItsSpeed) {
  static IlqSolver<Oncoming>::WS ws;
  Oncoming spec = scenario::oncoming<double, 150>(0);
  spec.x0(4) = 0.3;  // ego steering angle, rad
  spec.x0(5) = 1.0;  // ego acceleration, m/s^2
  const double v0 = spec.x0(3);
  const int K = Oncoming::P::K;

  const auto& settled = operating_point(spec, ws, 2.0);
  EXPECT_LT(std::abs(settled.x[K](4)), 1e-9);
  EXPECT_LT(std::abs(settled.x[K](5)), 1e-9);
  // The control is held over each 0.1 s step: a_k+1 = 0.8 a_k and
  // v_k+1 - v_k = (dt - dt^2) a_k = 0.09 a_k, so v -> v0 + 0.09 / 0.2 m/s.
  EXPECT_NEAR(settled.x[K](3), v0 + 0.45, 1e-9);
  // Settling is a feedback on the state, so the controls are its outputs.
  EXPECT_NEAR(settled.u[0](0), -0.6, 1e-12);  // omega = -2 phi
  EXPECT_NEAR(settled.u[0](1), -2.0, 1e-12);  // j = -2 a

  // Rate 0 is the old coasting start: phi held, so the ego turns circles
  // (a 4 m wheelbase at 0.3 rad: radius ~13 m, inside 150 steps).
  const auto& coasting = operating_point(spec, ws, 0.0);
  EXPECT_DOUBLE_EQ(coasting.x[K](4), 0.3);
  EXPECT_DOUBLE_EQ(coasting.x[K](5), 1.0);
}

TEST(ColdStart, SettlingChangesNothingFromRest) {
  // The scenarios start with phi = a = 0: the settling start is the coasting
  // start, bit for bit, and so is the solve.
  static IlqSolver<Oncoming>::WS a, b;
  const Oncoming spec = scenario::oncoming<double, 150>(0);
  SolverOptions<double> settle;
  settle.cold_start = ColdStart::settle;
  SolverOptions<double> coast = settle;
  coast.settle_rate_per_s = 0.0;
  const auto& sa = IlqSolver<Oncoming>::solve(spec, a, settle);
  const auto& sb = IlqSolver<Oncoming>::solve(spec, b, coast);
  EXPECT_EQ(sa.iterations, sb.iterations);
  for (int k = 0; k <= Oncoming::P::K; ++k)
    EXPECT_TRUE(a.solution.x[k] == b.solution.x[k]) << "step " << k;
}

// The worst lane row of the first operating point, over steps 1..K (m).
template <typename Spec>
double worst_lane_row_m(const Spec& spec, const Trajectory<typename Spec::P>& traj) {
  double worst = -1e300;
  for (int r = 0; r < spec.num_rows; ++r) {
    if (spec.rows[r].kind != RowKind::lane) continue;
    for (int k = 1; k <= Spec::P::K; ++k)
      worst = std::max(worst, double(constraint_value(spec, spec.rows[r], traj.x[k]).value));
  }
  return worst;
}

TEST(ColdStart, TheOthersKeepTheirLanesAndTheEgoSettles) {
  // Settling drives the intersection's left turner straight on, 86 m past
  // its lane row at the worst step; others_keep_lanes has every other player follow
  // its own lane at the speed it has at x_0, and the worst row is broken by
  // 3.1 m where the lane keeper (a plain tracker, not the game) runs wide
  // of the turn. The ego, started 1 m left of its lane's centre, settles:
  // it holds that line instead of being steered back.
  static IlqSolver<Intersection>::WS ws;
  Intersection spec = scenario::intersection<double, 150>(0);
  constexpr int K = Intersection::P::K;
  const double settled_m = worst_lane_row_m(spec, operating_point(spec, ws, 2.0));
  const double kept_m =
      worst_lane_row_m(spec, operating_point(spec, ws, 2.0, ColdStart::others_keep_lanes));
  EXPECT_GT(settled_m, 50.0);
  EXPECT_LT(kept_m, 5.0);

  spec.x0(0) -= 1.0;  // ego p_x, m: its lane runs along +y
  const auto& kept = operating_point(spec, ws, 2.0, ColdStart::others_keep_lanes);
  EXPECT_DOUBLE_EQ(kept.x[K](0), spec.x0(0));
  static_for<Intersection::P::N>([&](auto I) {
    constexpr int o = Intersection::P::state_offset[I];
    EXPECT_NEAR(kept.x[K](o + 3), spec.x0(o + 3), 0.05) << "player " << int(I);
  });
}

TEST(ColdStart, ConvergesFromStatesAlongItsOwnPlan) {
  // Intersection, T_adv = 1 s: cold solves from the converged plan's x_k,
  // k = 1..10, where every car is steering and accelerating. Coasting
  // converged from 1 of the 10 (the ego's frozen steering angle made the
  // first rollout a circle); settling converged from 8 when this test was
  // written. Today both cold starts converge from all 10, and so do the
  // intersection's settings (the benign start with half the cold inner
  // budget; from settling that budget converges none of the 10).
  static IlqSolver<Intersection>::WS plan, ws;
  const Intersection spec = scenario::intersection<double, 150>(10);
  ASSERT_EQ(IlqSolver<Intersection>::solve(spec, plan, SolverOptions<double>{}).status,
            SolveStatus::converged);
  struct Setting {
    const char* name;
    SolverOptions<double> opt;
  };
  Setting settings[] = {{"settle", {}},
                        {"others_keep_lanes", {}},
                        {"the intersection's settings", scenario::solver_options<Intersection>()}};
  settings[1].opt.cold_start = ColdStart::others_keep_lanes;
  for (const Setting& s : settings) {
    int converged = 0;
    for (int k = 1; k <= 10; ++k) {
      Intersection from = spec;
      from.x0 = plan.solution.x[k];
      const auto& st = IlqSolver<Intersection>::solve(from, ws, s.opt);
      EXPECT_TRUE(test::solution_is_finite(ws)) << "k = " << k;
      converged += st.status == SolveStatus::converged;
    }
    EXPECT_GE(converged, 7) << s.name;
    std::printf("%s: %d of 10 converged\n", s.name, converged);
  }
}

TEST(ColdStart, CutShortItSaysMaxIterationsAndHowFarItsPlanIsOutside) {
  // A budget spent before the penalties reach their cap proves nothing
  // about feasibility, so the status is max_iterations, not infeasible; it
  // does not promise a plan that meets its rows either: the caller reads
  // max_violation, which is the returned plan's own (intersection,
  // T_adv = 0.5 s: 78 after 3 iterations of a cold solve).
  static IlqSolver<Intersection>::WS ws;
  const Intersection spec = scenario::intersection<double, 150>(5);
  SolverOptions<double> opt;
  opt.max_iterations = 3;
  const auto& st = IlqSolver<Intersection>::solve(spec, ws, opt);
  EXPECT_EQ(st.status, SolveStatus::max_iterations);
  EXPECT_STREQ(to_string(st.stop), "iteration_budget");
  EXPECT_EQ(st.iterations, 3);
  EXPECT_GT(st.max_violation, opt.tol_constraint);
  EXPECT_EQ(st.max_violation, test::plan_violation(spec, ws.solution));
  EXPECT_TRUE(test::solution_is_finite(ws));
}

}  // namespace
}  // namespace vigil::planner
