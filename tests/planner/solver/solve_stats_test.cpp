// What a solve reports describes the plan it returns:
// - the merit is the one at the returned plan, whichever iterate that is;
// - a solve that returns no plan says so in every number (no zeros posing
//   as a feasible plan);
// - a warm start whose multipliers no augmented Lagrangian could reach is
//   dropped for a cold start, not carried from one failed re-solve to the next.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
constexpr double kInf = std::numeric_limits<double>::infinity();

Solver::WS& workspace() {
  static Solver::WS ws;
  return ws;
}

// A warm re-solve of the same game with no iteration allowed measures the
// merit at the plan it was given, under the multipliers it carries: the
// plan the first solve returned. The two must agree. Before 2026-12-23 the
// merit was the one at the iterate before the last step (oncoming, T_adv 0:
// 0.297 against 0.0161).
TEST(SolveStats, MeritIsTheReturnedPlans) {
  const Spec spec = scenario::oncoming<double, 150>(0);
  auto& ws = workspace();
  for (const int budget : {2, 5, 400}) {
    SCOPED_TRACE(testing::Message() << "budget " << budget << " iterations");
    SolverOptions<double> opt;
    opt.max_iterations = budget;
    const double merit = Solver::solve(spec, ws, opt).merit;
    ASSERT_TRUE(ws.has_solution);
    ASSERT_TRUE(std::isfinite(merit));
    opt.max_iterations = 0;
    const auto& again = Solver::resolve(spec, ws, opt);
    ASSERT_TRUE(again.warm_started);
    ASSERT_FALSE(again.warm_dropped);
    EXPECT_EQ(again.iterations, 0);
    EXPECT_NEAR(again.merit, merit, 1e-12 * (1 + merit));
  }
}

// A start at 1e5 m/s leaves the bounded region in the first rollout.
TEST(SolveStats, ASolveWithoutAPlanReportsNone) {
  Spec spec = scenario::oncoming<double, 150>(0);
  spec.x0(3) = 1e5;  // ego speed, m/s
  auto& ws = workspace();
  const auto& st = Solver::solve(spec, ws, SolverOptions<double>{});
  EXPECT_EQ(st.status, SolveStatus::diverged);
  EXPECT_FALSE(ws.has_solution);
  EXPECT_EQ(st.max_violation, kInf);  // not 0, which reads "feasible"
  EXPECT_EQ(st.merit, kInf);
  EXPECT_TRUE(test::stats_have_no_nan(st));
}

// A rejected game returns no plan either.
TEST(SolveStats, ARejectedGameReportsNoPlan) {
  Spec spec = scenario::oncoming<double, 150>(0);
  spec.dt_s = 0;
  auto& ws = workspace();
  const auto& st = Solver::solve(spec, ws, SolverOptions<double>{});
  EXPECT_EQ(st.status, SolveStatus::invalid_input);
  EXPECT_EQ(st.max_violation, kInf);
}

// Multipliers that are NaN, negative, or a penalty that is not positive:
// with any of them the old solver ran its sweeps on NaN, said `diverged`
// with has_solution still set, and failed every later re-solve alike.
TEST(SolveStats, UnreachableWarmMultipliersAreDroppedForAColdStart) {
  const Spec spec = scenario::oncoming<double, 150>(0);
  static Solver::WS cold;
  const auto& ref = Solver::solve(spec, cold, SolverOptions<double>{});
  ASSERT_EQ(ref.status, SolveStatus::converged);
  struct Corruption {
    const char* what;
    void (*apply)(Solver::WS&);
  };
  const Corruption corruptions[] = {
      {"NaN lambda", [](Solver::WS& w) { w.lambda[20][0] = std::nan(""); }},
      {"negative lambda", [](Solver::WS& w) { w.lambda[K][1] = -1.0; }},
      {"infinite lambda", [](Solver::WS& w) { w.lambda[3][2] = kInf; }},
      {"zero mu", [](Solver::WS& w) { w.mu[0] = 0.0; }},
      {"NaN mu", [](Solver::WS& w) { w.mu[4] = std::nan(""); }},
  };
  auto& ws = workspace();
  for (const auto& c : corruptions) {
    SCOPED_TRACE(c.what);
    ASSERT_EQ(Solver::solve(spec, ws, SolverOptions<double>{}).status, SolveStatus::converged);
    c.apply(ws);
    for (int twice = 0; twice < 2; ++twice) {
      const auto& st = Solver::resolve(spec, ws, SolverOptions<double>{});
      EXPECT_TRUE(st.warm_started);
      EXPECT_EQ(st.warm_dropped, twice == 0);
      EXPECT_EQ(st.status, SolveStatus::converged);
      EXPECT_TRUE(ws.has_solution);
    }
    // Dropped, it is the cold solve to the bit.
    Solver::solve(spec, ws, SolverOptions<double>{});
    c.apply(ws);
    const auto& st = Solver::resolve(spec, ws, SolverOptions<double>{});
    EXPECT_EQ(st.iterations, ref.iterations);
    for (int k = 0; k <= K; ++k) ASSERT_EQ(ws.solution.x[k], cold.solution.x[k]) << "k " << k;
  }
}

}  // namespace
}  // namespace vigil::planner
