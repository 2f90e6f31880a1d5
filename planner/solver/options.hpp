#pragma once
// Tuning of the ILQ iteration and the augmented Lagrangian (math.md §5, §6).

#include <cstdint>

namespace vigil::planner {

// The operating point a cold solve starts from, with zero multipliers.
enum class ColdStart : std::uint8_t {
  // Every player settles (u = -G x with each model's settling_gain): wheels
  // straightened, speed held. The nearest to "nobody does anything".
  settle,
  // The firmware's benign prediction (planner/control/benign_prediction.hpp):
  // every other player keeps its own lane at the speed it has at x_0,
  // slower in the lane's bends, and the ego settles. Settling leaves the
  // intersection's left turner going straight on, 86 m out of its lane;
  // from this start the intersection's cold solves take fewer iterations
  // (0.5 s: 99 instead of 183, before its other settings). Not the
  // default: in oncoming's SIL runs, where a cold restart finds the other
  // car drifting toward the ego, starting it back in its lane led 18 of the
  // 20 distracted runs at T_adv 4 s into a collision (settling: none). The
  // intersection's settings use it (planner/scenarios/game_settings.hpp).
  others_keep_lanes,
};

template <typename Scalar>
struct SolverOptions {
  int max_iterations = 400;       // ILQ iterations over all outer iterations
  int max_inner_iterations = 40;  // per augmented-Lagrangian outer iteration
  // ... in a cold solve (a cold start, or a warm start dropped for one),
  // whose multipliers start at zero and are far from where they end.
  int max_inner_iterations_cold = 40;
  int max_outer_iterations = 20;
  int max_halvings = 12;           // feed-forward halvings before the LQ step is damped
  int max_damping_increases = 3;   // Levenberg-Marquardt increases before the step stalls
  Scalar damping_min = Scalar(1);  // first damping added to R_ii
  Scalar damping_growth = Scalar(10);
  Scalar trust_radius = Scalar(5);  // max change of any state coordinate per step (m, rad, m/s)
  // A step may raise the worst constraint violation to at most
  // max(violation + slack, factor * violation) (m, m/s, rad); 0 turns it off.
  Scalar step_violation_slack = Scalar(0.2);
  Scalar step_violation_factor = Scalar(2);
  Scalar tol_x = Scalar(1e-3);  // convergence: max |x_new - x| over the trajectory (m, rad, m/s)
  // While polishing, a step whose change stops shrinking halves the step
  // scale eta, down to this floor; 1 turns the relaxation off. The test
  // above is on the relaxed step, so at eta = 1/8 the full step may be up
  // to 8 tol_x (SolveStats::last_step_scale says which).
  Scalar polish_step_floor = Scalar(0.125);
  Scalar tol_x_loose = Scalar(5e-2);     // inner tolerance while constraints are far from met
  Scalar tol_merit = Scalar(1e-10);      // or: squared first-order residual below this
  Scalar tol_constraint = Scalar(1e-3);  // success: max c <= this (m, m/s, rad)
  // Once the worst row is within backoff_below of its bound, the penalties
  // aim at c + constraint_backoff <= 0, a margin inside every bound (m, m/s,
  // rad); success is still judged on c itself. Aimed at the bound, the
  // augmented Lagrangian approaches it from outside and slowly: 5 of 16
  // intersection T_adv points sat at 1-5e-3 for hundreds of iterations and
  // ended `infeasible`. Aimed 5 mm inside, all 16 converge. Engaged from
  // 0.5 instead of 0.05, it also changed the infeasible games' plans, and
  // the SIL campaign's stops: 21 collisions of 160 instead of none.
  Scalar constraint_backoff = Scalar(5e-3);
  Scalar backoff_below = Scalar(5e-2);
  // Inexact augmented Lagrangian: between multiplier updates the inner
  // solve stops once the trajectory moves less than this fraction of the
  // worst violation (within [tol_x, tol_x_loose]).
  Scalar inner_tolerance_factor = Scalar(0.5);
  Scalar mu_initial = Scalar(10);      // rows that couple two players (proximity)
  Scalar mu_initial_own = Scalar(10);  // rows on one player's own state
  Scalar mu_growth = Scalar(10);
  Scalar mu_max = Scalar(1e6);  // the cap; a violation left at the cap is "infeasible"
  // A row's mu grows only when its violation did not shrink by this factor.
  Scalar violation_shrink = Scalar(0.25);
  Scalar divergence_bound = Scalar(1e6);  // |x| beyond this counts as diverged
  // A warm re-solve of a new game (a relative window that is not empty)
  // takes its first step without the numerical regularisation
  // (IlqSolver::predicts; planner/EXPERIMENTS.md, "The predictor step").
  bool predictor_step = true;
  // ... and, from a start that met every row, a row at the penalty cap
  // still gets lambda steps while its violation shrinks
  // (IlqSolver::still_shrinking_from_feasible).
  bool warm_cap_steps = true;
  ColdStart cold_start = ColdStart::settle;
  // Settling: every player's actuator states (a car's steering angle and
  // acceleration) decay at this rate (1/s) instead of being held, so a start
  // with the wheels turned does not roll out as a circle for the whole
  // horizon. 0 holds them (pure coasting). Either cold start's first gains.
  Scalar settle_rate_per_s = Scalar(2);
};

}  // namespace vigil::planner
