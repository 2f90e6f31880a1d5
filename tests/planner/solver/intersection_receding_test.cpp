// The receding horizon of the intersection game (math.md §7), which
// RecedingHorizon covers for oncoming: 200 warm re-solves at T_adv = 0, and
// at 0.5 s with an absolute window; and a re-solve cut short by its budget.
#include <gtest/gtest.h>

#include <iostream>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/solver/warm_start.hpp"
#include "receding.hpp"

namespace vigil::planner {
namespace {

// A cold solve that converges, then 200 re-solves that all converge,
// honestly, in a tenth of the cold solve's iterations on average.
template <typename Spec>
void expect_every_resolve_converges_fast(Spec& spec) {
  const test::Record run = test::receding(spec);
  std::cout << "[          ] " << run << '\n';
  expect_no_failure(run);
  ASSERT_EQ(run.cold_status, SolveStatus::converged);
  EXPECT_EQ(run.count[int(SolveStatus::converged)], test::kResolves);
  EXPECT_EQ(run.dishonest, 0);
  EXPECT_LE(test::mean_warm(run), run.cold_iterations / 10.0);
  EXPECT_EQ(run.predicted, 0) << "the re-solve is the old game's subgame: nothing to predict";
}

// T_adv = 0, the three players cooperative. Measured (ec1e0ad): cold 147
// iterations; all 200 re-solves converged, mean 4.2 iterations (max 24: the
// pedestrian's and the left turner's passing steps enter the plan's first
// second). The bound, a tenth of the cold count (14.7), leaves a factor ~3.5.
// Before the constraint margin (886368d) 12 of 20 noisy cycles of
// vigil-robustness converged at this point; without noise this test is
// about the loop, not about noise.
TEST(IntersectionRecedingHorizon, BenignGameAlwaysConvergesWithFewIterations) {
  static auto spec = scenario::intersection<double, 150>(0);
  expect_every_resolve_converges_fast(spec);
}

// T_adv = 0.5 s with the window fixed in world time: each re-solve is the
// subgame of the last one, so the shifted plan is nearly its equilibrium
// (with the relative window each re-solve is a new game; see README,
// "Benchmarks"). After 5 re-solves the window is empty. Measured (601be07):
// cold 183 iterations, all 200 converged, mean 2.2 (max 9); with the
// relative window the same loop means 106 and this test fails.
TEST(IntersectionRecedingHorizon, AbsoluteWindowReSolvesAreTheSubgame) {
  static auto spec = scenario::intersection<double, 150>(5);
  spec.anchor = WindowAnchor::absolute;
  expect_every_resolve_converges_fast(spec);
}

// The relative window, as the firmware runs it: every re-solve is a new
// game (its window covers one more step of the shifted plan), each starts
// with the predictor step (IlqSolver::predicts), and at least
// `min_converged` of them converge, in a median of 12 iterations or fewer,
// the first of them (vigil-bench's warm row) in `max_first` or fewer.
template <typename Spec>
void expect_new_games_mostly_converge_fast(Spec& spec, int min_converged, int max_first) {
  const test::Record run = test::receding(spec);
  std::cout << "[          ] " << run << "; median " << test::median_warm(run) << ", first "
            << run.iterations[0] << '\n';
  expect_no_failure(run);
  ASSERT_EQ(run.cold_status, SolveStatus::converged);
  EXPECT_EQ(run.predicted, test::kResolves);
  EXPECT_EQ(run.dishonest, 0);
  EXPECT_GE(run.count[int(SolveStatus::converged)], min_converged);
  EXPECT_LE(run.max_violation_after_first_converged, SolverOptions<double>{}.tol_constraint);
  EXPECT_LE(test::median_warm(run), 12);
  EXPECT_LE(run.iterations[0], max_first);
}

// T_adv = 0.5 s. Measured (2026-12-24, the game's tol_x of 5e-3): 199 of
// 200 converged, median 7 iterations (mean 8.4), the first in 12, every
// plan within its rows. At tol_x 1e-3 the median was 18 and the first 34,
// and this test fails on both; with `predictor_step` off too, the median
// was 114.
TEST(IntersectionRecedingHorizon, RelativeWindowReSolvesStartFromAPredictor) {
  static auto spec = scenario::intersection<double, 150>(5);
  expect_new_games_mostly_converge_fast(spec, 190, 20);
}

// T_adv = 1 s. The predictor's first step leaves some re-solves on a row
// broken at the penalty cap, and those need the lambda steps a feasible
// start allows there (warm_cap_steps). Measured (2026-12-24, tol_x 5e-3):
// 199 of 200 converged, median 8 (mean 10.3), the first in 31. At tol_x
// 1e-3: 200 in a median of 18, and this test fails on the median; earlier
// there, without the cap steps 173 converged (it fails on the count), and
// without the predictor 197 in a median of 96.
TEST(IntersectionRecedingHorizon, RelativeWindowAtTAdv1ReSolvesMostlyConvergeFast) {
  static auto spec = scenario::intersection<double, 150>(10);
  expect_new_games_mostly_converge_fast(spec, 185, 40);
}

// The predictor needs every R_ii positive: with an input weight of 0 the
// unregularised S may be singular, so that re-solve is regularised from
// its first step, and still finite. Off in the options, it is off.
TEST(IntersectionRecedingHorizon, NoPredictorWithoutAPositiveInputWeightOrWhenSwitchedOff) {
  using Solver = IlqSolver<scenario::IntersectionSpec<double, 150>>;
  static Solver::WS ws, shifted;
  auto spec = scenario::intersection<double, 150>(5);
  SolverOptions<double> opt;
  ASSERT_EQ(Solver::solve(spec, ws, opt).status, SolveStatus::converged);
  EXPECT_FALSE(ws.stats.predicted) << "a cold solve has no equilibrium to predict from";
  spec.x0 = ws.solution.x[1];
  shift_solution(spec, ws, 1);
  shifted = ws;
  EXPECT_TRUE(Solver::resolve(spec, ws, opt).predicted);
  ws = shifted;
  opt.predictor_step = false;
  const auto& off = Solver::resolve(spec, ws, opt);
  EXPECT_FALSE(off.predicted);
  EXPECT_EQ(off.status, SolveStatus::converged);
  ws = shifted;
  opt.predictor_step = true;
  spec.input_weight(0) = 0.0;  // the ego's steering rate: free but for the regularisation
  const auto& zero = Solver::resolve(spec, ws, opt);
  EXPECT_FALSE(zero.predicted);
  EXPECT_TRUE(test::finite(ws));
}

// A re-solve stopped early (by its budget here, by a deadline in the loop)
// returns the best plan it has seen, and the plan it started from is one
// of them. T_adv = 1 s, relative window. Five iterations: the iterate
// has left the rows (8.8e-2 at e447df2, before the start counted) while the
// shifted plan met them, so the start is what comes back. Thirty (the full
// re-solve takes 40 since the intersection's own settings): the plan is the
// latest of those that meet every row, not the one with the most room.
TEST(IntersectionRecedingHorizon, ReSolveCutShortIsNoWorseThanItsStart) {
  using Solver = IlqSolver<scenario::IntersectionSpec<double, 150>>;
  static Solver::WS ws, shifted;
  auto spec = scenario::intersection<double, 150>(10);
  const SolverOptions<double> opt = scenario::solver_options<decltype(spec)>();
  ASSERT_EQ(Solver::solve(spec, ws, opt).status, SolveStatus::converged);
  spec.x0 = ws.solution.x[1];
  shift_solution(spec, ws, 1);
  shifted = ws;
  const double start = test::plan_violation(spec, ws.solution);
  ASSERT_LE(start, opt.tol_constraint);
  for (int budget : {5, 30}) {
    ws = shifted;
    SolverOptions<double> cut = opt;
    cut.max_iterations = budget;
    const auto& st = Solver::resolve(spec, ws, cut);
    EXPECT_EQ(st.status, SolveStatus::max_iterations) << budget << " iterations";
    EXPECT_LE(st.max_violation, opt.tol_constraint) << budget << " iterations";
  }
  // The last plan: not the shifted one, which has the most room (-2.9e-3).
  EXPECT_GT(ws.stats.max_violation, start);
}

}  // namespace
}  // namespace vigil::planner
