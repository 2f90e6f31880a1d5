// Receding horizon (math.md §7): 200 consecutive re-solves, each from the
// state the previous plan reaches after one step, warm-started from that plan
// shifted by one step. They never fail and need far fewer iterations than a
// cold start; absolute adversarial windows slide toward step 0 (§8: the
// reference code crashed on the first warm start by mixing the two).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"
#include "receding.hpp"
#include "solver_checks.hpp"

namespace vigil::planner {
namespace {

// K = 150 as in the issue: 200 warm re-solves take ~1 s (T_adv = 0) and
// 2-15 s (T_adv = 2.5 s, depending on the solver version) in Release, so the
// whole file stays well under a minute without a smaller horizon.
using Spec = scenario::OncomingSpec<double, 150>;
using test::kResolves;
using test::mean_warm;
using test::receding;
using test::Record;

// T_adv = 0: the benign game. Every re-solve converges. Measured (solver of
// commit 0b1246c): cold 68 iterations; warm mean 2.07 (max 15, the first
// one); later solver edits gave cold 54, warm 2.0. The bound, a tenth of
// the cold count (6.8), leaves a factor ~3 of margin and is far stricter
// than the "far fewer" (a third would be 22.7).
TEST(RecedingHorizon, BenignGameAlwaysConvergesWithFewIterations) {
  static Spec spec = scenario::oncoming<double, 150>(0);
  const Record run = receding(spec);
  std::cout << "[          ] " << run << '\n';
  expect_no_failure(run);
  ASSERT_EQ(run.cold_status, SolveStatus::converged);
  EXPECT_EQ(run.count[int(SolveStatus::converged)], kResolves);
  EXPECT_EQ(run.dishonest, 0);
  EXPECT_LE(mean_warm(run), run.cold_iterations / 10.0);
}

// T_adv = 2.5 s with a relative window: the adversary is imagined hostile
// for the next 2.5 s at every re-solve, so the game never relaxes. Whether it
// is feasible at all is the solver's call (scenarios.md §1); what must hold
// is that no re-solve fails (diverged, rejected, NaN), every "converged" is
// honest (constraints met), and re-solves are cheap. The plans' x[1] may
// itself violate a row slightly (the least-violating plan of an infeasible
// game steers past 0.6 rad at step 1), so many re-solves then carry
// input_error initial_state_violates and end infeasible unless the plan
// meets every row from step 1 on.
// Measured (solver of commit 0b1246c): cold infeasible after 119
// iterations; warm all infeasible, mean 11.2 (max 82). Trust-region solver:
// cold max_iterations (400); warm 199 infeasible + 1 max_iterations, mean
// 5.4. Bound: cold / 3.
TEST(RecedingHorizon, HostileRelativeWindowNeverFails) {
  static Spec spec = scenario::oncoming<double, 150>(steps_before(2.5, 0.1));
  const Record run = receding(spec);
  std::cout << "[          ] " << run << '\n';
  expect_no_failure(run);
  EXPECT_EQ(run.dishonest, 0);
  EXPECT_LE(mean_warm(run), run.cold_iterations / 3.0);
}

// T_adv = 2.5 s fixed in world time: the window [0, 25) slides to
// [0, max(0, 25 - s)) and is empty from the 25th re-solve on. By then x_0
// has followed the plans of an infeasible game, whose imagined adversary
// closed in, and whether the benign game that remains is solvable from
// there depends on where those plans went, which is rounding: converged
// from re-solve 38 (merit line search), 140 and 177 (two trust-region
// builds), 92 (main at 77d959e), and never with the LQ step player by
// player (the ego turned round in the infeasible phase). So only what holds
// for every draw is asserted: no failure, honest statuses, the window where
// it belongs, re-solves far cheaper than the cold solve. The feasible game's
// subgame re-solves are the next test.
TEST(RecedingHorizon, AbsoluteWindowSlidesThroughAnInfeasibleGame) {
  static Spec spec = scenario::oncoming<double, 150>(steps_before(2.5, 0.1));
  spec.anchor = WindowAnchor::absolute;
  const Record run = receding(spec);
  std::cout << "[          ] " << run << '\n';
  expect_no_failure(run);
  EXPECT_EQ(run.dishonest, 0);
  EXPECT_EQ(spec.window[1].begin, 0);
  EXPECT_EQ(spec.window[1].end, 0);
  EXPECT_LE(mean_warm(run), run.cold_iterations / 10.0);
}

// T_adv = 1.5 s fixed in world time, a game with a plan: each re-solve is
// the previous game's subgame, whose equilibrium the shifted plan nearly
// is, so all 200 converge, through the window's end at re-solve 15.
// Measured: cold 257 iterations, warm 401 in all (mean 2.0). Bound: cold / 10.
TEST(RecedingHorizon, AbsoluteWindowReSolvesOfAFeasibleGameAreItsSubgame) {
  static Spec spec = scenario::oncoming<double, 150>(steps_before(1.5, 0.1));
  spec.anchor = WindowAnchor::absolute;
  const Record run = receding(spec);
  std::cout << "[          ] " << run << '\n';
  expect_no_failure(run);
  ASSERT_EQ(run.cold_status, SolveStatus::converged);
  EXPECT_EQ(run.count[int(SolveStatus::converged)], kResolves);
  EXPECT_EQ(run.dishonest, 0);
  EXPECT_EQ(spec.window[1].end, 0);
  EXPECT_LE(mean_warm(run), run.cold_iterations / 10.0);
}

// shift_windows on its own: absolute windows that start later than step 0
// move by s and clamp at 0; relative ones do not move.
TEST(RecedingHorizon, ShiftMovesOnlyAbsoluteWindows) {
  static Spec spec = scenario::oncoming<double, 150>(0);
  for (const int s : {0, 1, 5, 10, 29, 30, 31, 200}) {
    spec.window[1] = Window{10, 30};
    spec.anchor = WindowAnchor::absolute;
    shift_windows(spec, s);
    EXPECT_EQ(spec.window[1].begin, std::max(0, 10 - s)) << s;
    EXPECT_EQ(spec.window[1].end, std::max(0, 30 - s)) << s;
    EXPECT_EQ(spec.window[0].end, 0);
    spec.window[1] = Window{10, 30};
    spec.anchor = WindowAnchor::relative;
    shift_windows(spec, s);
    EXPECT_EQ(spec.window[1].begin, 10) << s;
    EXPECT_EQ(spec.window[1].end, 30) << s;
  }
}

}  // namespace
}  // namespace vigil::planner
