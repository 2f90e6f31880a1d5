#pragma once
// The solver settings each built-in game ships with: SolverOptions' defaults,
// but for the intersection's shape (planner/EXPERIMENTS.md, "The
// intersection's own settings"). Every caller that solves a game, the
// firmware loop included, takes them from here, so the benchmark, the tools
// and the loop run the same solver.
#include "planner/scenarios/intersection.hpp"
#include "planner/solver/options.hpp"

namespace vigil::planner::scenario {

template <typename Spec>
struct GameSettings {
  static SolverOptions<typename Spec::Scalar> options() { return {}; }
};

// Settling sends the left turner straight on, 86 m out of its curved lane,
// and the first 50 cold iterations go to dragging it back; keeping the
// others in their lanes starts the game near its plans. From there the cold
// solve at T_adv 0 spent 40 of its 129 iterations in one inner solve cycling
// at fixed multipliers; half that inner budget ends such a cycle with a
// multiplier update (cold at 038c49b: 110 and 113 iterations at T_adv 0 and
// 0.5 s, against 147 and 183). The pair is this game's: oncoming's SIL runs
// collide more with either (planner/solver/options.hpp), and from the
// settling start the shorter inner budget converges none of ColdStart's ten
// mid-manoeuvre states.
//
// Its plans converge linearly, by 0.9-0.97 per iteration, so tol_x = 1e-3
// buys no accuracy: against plans iterated 400 times at 1e-4, those at 1e-3
// are 0.10-0.17 m away, those at 5e-3 (the margin every row aims inside)
// 0.13-0.18 m, the ego's cost within 0.17 % and 0.27 % of theirs, the
// closest approach the same to 1 mm. It ends each solve 7-22 iterations
// sooner: the warm re-solve at T_adv 0.5 s takes 12 instead of 34.
template <typename Scalar, int K>
struct GameSettings<IntersectionSpec<Scalar, K>> {
  static SolverOptions<Scalar> options() {
    SolverOptions<Scalar> o;
    o.cold_start = ColdStart::others_keep_lanes;
    o.max_inner_iterations_cold = 20;
    o.tol_x = Scalar(5e-3);
    return o;
  }
};

template <typename Spec>
SolverOptions<typename Spec::Scalar> solver_options() {
  return GameSettings<Spec>::options();
}

}  // namespace vigil::planner::scenario
