#pragma once
// ILQGames with an augmented Lagrangian (math.md §5-§7), on a caller-owned
// Workspace. Anytime: the caller's deadline is polled before every iteration
// and line-search trial, and the best iterate so far is always returned
// (planner/solver/deadline.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/control/benign_prediction.hpp"
#include "planner/core/status.hpp"
#include "planner/lq/lq_feedback_nash.hpp"
#include "planner/solver/constraint_state.hpp"
#include "planner/solver/deadline.hpp"
#include "planner/solver/game_spec.hpp"
#include "planner/solver/options.hpp"
#include "planner/solver/step_models.hpp"
#include "planner/solver/validate.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::planner {

template <typename Spec, int MaxMerit = 64>
class IlqSolver {
 public:
  using P = typename Spec::P;
  using Scalar = typename P::Scalar;
  using WS = Workspace<Spec, MaxMerit>;
  using Options = SolverOptions<Scalar>;
  using Stats = SolveStats<Scalar, P::N, MaxMerit>;
  static constexpr int K = P::K, N = P::N;

  // Cold start: zero multipliers, from the operating point opt.cold_start
  // names (by default every player settles: wheels straightened, speed
  // held).
  template <typename Deadline = NoDeadline>
  static const Stats& solve(const Spec& spec, WS& ws, const Options& opt,
                            Deadline&& deadline = {}) {
    return run(spec, ws, opt, deadline, false);
  }

  // Warm start from the solution already in ws, shifted by shift_steps
  // (shift_solution) or not: the previous strategy is rolled out from the
  // new x_0, and multipliers and penalties carry over. A strategy that
  // cannot be followed from there (its rollout leaves the trust region
  // around the plan) is dropped for a cold start (stats.warm_dropped).
  // After a solve that did not converge, solve() is the one to call: the
  // carried penalties sit at their cap, and a re-solve from there can end
  // at once on a worse plan (README, "Using the solver").
  template <typename Deadline = NoDeadline>
  static const Stats& resolve(const Spec& spec, WS& ws, const Options& opt,
                              Deadline&& deadline = {}) {
    if (!ws.has_solution) return solve(spec, ws, opt, deadline);
    return run(spec, ws, opt, deadline, true);
  }

 public:
  // Rows on one player's own state (lane, speed, steering) start stiff: they
  // are convex in that state and keep every player's motion physical while
  // the coupling rows (proximity) are still soft.
  static void reset_penalties(const Spec& spec, WS& ws, const Options& opt) {
    for (int r = 0; r < Spec::kMaxRows; ++r)
      ws.mu[r] = r < spec.num_rows && spec.rows[r].kind != RowKind::proximity ? opt.mu_initial_own
                                                                              : opt.mu_initial;
  }

 private:
  // The cold start's plan, with the settling gains about it (so the first
  // rollout is the plan itself), and zero multipliers. Settling is that
  // strategy about a zero plan.
  static void cold_start(const Spec& spec, WS& ws, const Options& opt, const ServiceHook& service) {
    ws.gain[0].setZero();
    static_for<N>([&](auto I) {
      constexpr int i = I, oi = P::state_offset[i], ci = P::control_offset[i];
      using M = typename P::template Model<i>;
      ws.gain[0].template block<M::kControls, M::kStates>(ci, oi) =
          M::settling_gain(opt.settle_rate_per_s);
    });
    for (int k = 0; k < K; ++k) ws.gain[k] = ws.gain[0];
    if (opt.cold_start == ColdStart::others_keep_lanes) {
      control::predict_benign(spec, K, opt.settle_rate_per_s, ws.solution, service);
    } else {
      for (int k = 0; k <= K; ++k) ws.solution.x[k].setZero();
      for (int k = 0; k < K; ++k) ws.solution.u[k].setZero();
    }
    for (auto& row : ws.lambda) row.fill(Scalar(0));
  }

  // x_k from x_0 under u_k = ref.u_k - P_k (x_k - ref.x_k) - eta alpha_k,
  // into ws.candidate, keeping its stages (ws.stages) for the sweep if it is
  // accepted (accept_candidate). False when the rollout leaves the finite,
  // bounded region, or moves some x_k by more than `radius` from ref.x_k:
  // such a trial is rejected anyway, so it stops there (3 % fewer
  // instructions on the cold intersection, 29 % on oncoming at T_adv 2.5 s,
  // whose steps are cut 3.5 times each). `change` is then
  // max_k |x_k - ref.x_k| over the whole rollout.
  static bool rollout(const Spec& spec, WS& ws, const Trajectory<P>& ref, Scalar eta, Scalar bound,
                      Scalar radius, const ServiceHook& service, Scalar& change) {
    Trajectory<P>& out = ws.candidate;
    ws.stages_match_solution = false;
    out.x[0] = spec.x0;
    change = (out.x[0] - ref.x[0]).cwiseAbs().maxCoeff();
    if (!(change <= radius)) return false;
    for (int k = 0; k < K; ++k) {
      service.at_step(k);
      out.u[k] = ref.u[k] - ws.gain[k].lazyProduct(out.x[k] - ref.x[k]) - eta * ws.alpha[k];
      joint_step(spec, out.x[k], out.u[k], out.x[k + 1], static_cast<LinearModel<P>*>(nullptr),
                 &ws.stages[k]);
      if (!out.x[k + 1].allFinite() || out.x[k + 1].cwiseAbs().maxCoeff() > bound) return false;
      change = std::max(change, (out.x[k + 1] - ref.x[k + 1]).cwiseAbs().maxCoeff());
      if (change > radius) return false;
    }
    return true;
  }

  struct Sweep {
    Scalar merit;  // squared feedback first-order residual under the new gains
    bool finite;
  };

  // One backward sweep over ws.solution: linearise and quadraticise every
  // step, solve the LQ feedback Nash step into (ws.gain, ws.alpha), and
  // measure the merit (math.md §6.5) under the new gains. ws.regularise
  // false leaves the spec's numerical regularisation out (predicts()).
  static Sweep sweep_solution(const Spec& spec, WS& ws, const ServiceHook& service) {
    const Trajectory<P>& traj = ws.solution;
    quadraticise(spec, K, traj.x[K], static_cast<const typename P::Control*>(nullptr),
                 &ws.lambda[K], &ws.mu, Order::hessian, ws.quad, ws.backoff, ws.regularise);
    for (int i = 0; i < N; ++i) {
      ws.value.Z[i] = ws.quad.Q[i];
      ws.value.zeta[i] = ws.quad.l[i];
      ws.sensitivity[i] = ws.quad.l[i];
    }
    Sweep out{Scalar(0), true};
    typename P::State x_next;
    const bool reuse = ws.stages_match_solution && records_stages(spec);
    unsigned joint = (1u << N) - 1;  // what Z_i at K couples: read off it
    for (int k = K - 1; k >= 0; --k) {
      service.at_step(k);
      if (reuse)
        joint_linearisation(spec, ws.stages[k], ws.lin);
      else
        joint_step(spec, traj.x[k], traj.u[k], x_next, &ws.lin);
      quadraticise(spec, k, traj.x[k], &traj.u[k], &ws.lambda[k], &ws.mu, Order::hessian, ws.quad,
                   ws.backoff, ws.regularise);
      ws.quad.R.array() += ws.damping;
      const auto lq =
          lq_feedback_nash_step(ws.lin, ws.quad, ws.value, ws.gain[k], ws.alpha[k], joint);
      joint = lq.joint;
      if (lq.regularised) ++ws.stats.regularised_steps;
      if (!ws.gain[k].allFinite() || !ws.alpha[k].allFinite()) {
        out.finite = false;
        return out;
      }
      out.merit += feedback_gradient_step(ws.lin, ws.quad, ws.gain[k], ws.sensitivity);
    }
    out.finite = std::isfinite(out.merit);
    return out;
  }

  // The last rollout becomes the solution, step by step, so no
  // whole-trajectory temporary lands on the stack; its stages now match it.
  static void accept_candidate(WS& ws) {
    for (int k = 0; k <= K; ++k) ws.solution.x[k].swap(ws.candidate.x[k]);
    for (int k = 0; k < K; ++k) ws.solution.u[k].swap(ws.candidate.u[k]);
    ws.stages_match_solution = true;
  }

  // How far a plan is outside its bounds beyond the tolerance (NaN:
  // unboundedly). Room inside them is no merit: of two plans that meet
  // every row the later one is further on.
  static Scalar excess(const Options& opt, Scalar violation) {
    if (std::isnan(violation)) return std::numeric_limits<Scalar>::infinity();
    return violation > opt.tol_constraint ? violation - opt.tol_constraint : Scalar(0);
  }

  // A warm start's multipliers and penalties must be a state the augmented
  // Lagrangian can reach: finite, lambda >= 0 and mu > 0. Anything else
  // (a corrupted or hand-edited workspace) would make every sweep non-finite
  // and every later warm re-solve fail the same way.
  static bool multipliers_usable(const Spec& spec, const WS& ws) {
    for (int r = 0; r < spec.num_rows; ++r) {
      if (!(ws.mu[r] > Scalar(0)) || !std::isfinite(ws.mu[r])) return false;
      for (int k = 0; k <= K; ++k)
        if (!(ws.lambda[k][r] >= Scalar(0)) || !std::isfinite(ws.lambda[k][r])) return false;
    }
    return true;
  }

  static void keep_if_best(WS& ws, const Options& opt, Scalar violation) {
    if (excess(opt, violation) <= excess(opt, ws.best_violation) &&
        strategy_is_finite(ws.solution, ws.gain)) {
      ws.best_violation = violation;
      ws.best_merit = ws.stats.merit;
      ws.best = ws.solution;
      ws.best_gain = ws.gain;
    }
  }

  // The worst violation a step from `violation` may reach (step_violation_slack).
  static Scalar violation_ceiling(const Options& opt, Scalar violation) {
    if (!(opt.step_violation_slack > Scalar(0))) return std::numeric_limits<Scalar>::infinity();
    return std::max(violation + opt.step_violation_slack, opt.step_violation_factor * violation);
  }

  // A warm re-solve whose relative window is not empty is a new game: the
  // window now covers one more step of the shifted plan, which was the
  // equilibrium of the old one. The regularisation is a proximal term
  // (scenarios.md: 5 against the intersection's R = 0.1), so a regularised
  // step moves a control whose curvature is R only 0.1 / 5.1 of the way to
  // where the new game wants it: the intersection's re-solves at
  // T_adv 0.5 s took 106 iterations, the left turner's first jerk
  // shrinking by 0.97 each. The first step is therefore taken without the
  // regularisation, a continuation predictor from an equilibrium nearby;
  // the trust region and the violation ceiling still judge it, a step they
  // refuse is damped and re-swept with the regularisation, and every later
  // step has it. Every input weight must be positive for the unregularised
  // S to be invertible.
  static bool predicts(const Spec& spec, const Options& opt, bool warm) {
    if (!warm || !opt.predictor_step || spec.anchor != WindowAnchor::relative) return false;
    if (!(spec.input_weight.array() > Scalar(0)).all()) return false;
    if (spec.state_regularisation == Scalar(0) && spec.control_regularisation == Scalar(0))
      return false;
    for (int i = 0; i < N; ++i)
      if (spec.window[i].begin < spec.window[i].end && spec.window[i].begin < K) return true;
    return false;
  }

  // A row broken with its penalty at the cap ends the solve (penalty_cap)
  // before any multiplier update, so such a row never gets a lambda step.
  // In a warm re-solve whose start met every row, the game was feasible one
  // step ago and a row the iteration broke is one its multiplier can mend:
  // while the row's violation still shrinks by violation_shrink from one
  // update to the next (the first counts: a re-solve starts unmeasured),
  // lambda steps on. After the predictor's first step 20 of the
  // intersection's first 50 re-solves at T_adv 1 s ended on penalty_cap,
  // 3 with these steps.
  // Not from an infeasible start: there a lambda step of 1e6 x the
  // violation is too large (oncoming's receding re-solves at T_adv 2.5 s
  // took three times the iterations and ended further outside).
  static bool still_shrinking_from_feasible(const Options& opt, const WS& ws, bool feasible_warm,
                                            int r, Scalar now) {
    return feasible_warm && opt.warm_cap_steps && now <= opt.violation_shrink * ws.row_violation[r];
  }

  // stalled: no step inside the trust region even with damping; the iterate
  // is finite but this linearisation cannot improve it.
  enum class Inner { converged, stalled, budget, deadline, diverged };

  // ILQ iterations at fixed multipliers until the trajectory stops moving.
  // On entry ws.gain/ws.alpha hold the LQ step at ws.solution, and
  // `violation` is ws.solution's worst row.
  //
  // Step control is a trust region on the operating point (as iLQGames.jl):
  // the feed-forward is scaled by eta and halved until the rollout stays
  // finite and moves no coordinate by more than trust_radius. A game has no
  // single cost to decrease, and the first-order residual is dominated by
  // whichever player has the stiffest cost, so the merit is recorded but does
  // not gate steps. When halving does not help, the feedback gains themselves
  // destabilise the rollout (stiff penalties make them large), so R_ii is
  // damped (Levenberg-Marquardt), which shrinks the gains, and the LQ step is
  // recomputed at the same point. Full steps relax the damping again.
  //
  // A step must also not break the constraints much more than the iterate
  // does (violation_ceiling). Right after a multiplier update the stiff
  // rows' new pull can throw the whole trajectory across the others' bounds
  // (oncoming, T_adv = 1 s: a proximity row at mu = 1e4 sent the ego's
  // steering 0.8 rad past its stop within the 5 m trust region), and the
  // iteration never came back from there.
  template <typename Deadline>
  static Inner inner_solve(const Spec& spec, WS& ws, const Options& opt, Deadline& deadline,
                           const ServiceHook& service, Scalar& merit0, Scalar violation,
                           Scalar tol_x, bool polishing, int budget) {
    Stats& st = ws.stats;
    using Rows = std::array<Scalar, Spec::kMaxRows>;
    Scalar eta_cap = Scalar(1), last_change = Scalar(0);
    for (int it = 0; it < budget; ++it) {
      if (st.iterations >= opt.max_iterations) return Inner::budget;
      if (deadline.expired()) return Inner::deadline;
      ++st.iterations;
      st.push_merit(merit0);
      if (merit0 <= opt.tol_merit) return Inner::converged;

      bool accepted = false;
      Scalar eta = Scalar(1), change = Scalar(0), candidate_violation = Scalar(0);
      const Scalar ceiling = violation_ceiling(opt, violation);
      for (int attempt = 0; attempt <= opt.max_damping_increases && !accepted; ++attempt) {
        if (attempt > 0) {
          if (deadline.expired()) return Inner::deadline;
          ws.damping = std::max(opt.damping_min, ws.damping * opt.damping_growth);
          ++st.damping_increases;
          const Sweep again = sweep_solution(spec, ws, service);
          if (!again.finite) return Inner::diverged;
          merit0 = st.merit = again.merit;
        }
        eta = eta_cap;
        for (int h = 0; h <= opt.max_halvings; ++h, eta *= Scalar(0.5)) {
          if (h > 0) ++st.backtracks;
          if (deadline.expired()) return Inner::deadline;
          if (!rollout(spec, ws, ws.solution, eta, opt.divergence_bound, opt.trust_radius, service,
                       change))
            continue;
          candidate_violation =
              max_violation(spec, ws.candidate, 1, static_cast<Rows*>(nullptr)).max;
          if (candidate_violation <= ceiling) {
            accepted = true;
            break;
          }
        }
      }
      if (!accepted) return Inner::stalled;
      // Polishing a feasible point, the multipliers are fixed and so is the
      // map x -> G(x) being iterated. A change that no longer shrinks is an
      // oscillation about its fixed point (intersection, T_adv = 1: 1.7e-3
      // per iteration for 50 iterations); the relaxed step x + eta (G(x) - x)
      // has the same fixed point and damps it.
      if (polishing && it > 0 && change > Scalar(0.98) * last_change)
        eta_cap = std::max(eta_cap * Scalar(0.5), std::min(opt.polish_step_floor, Scalar(1)));
      last_change = change;
      if (eta == Scalar(1)) ws.damping /= opt.damping_growth;
      if (ws.damping < opt.damping_min) ws.damping = Scalar(0);
      accept_candidate(ws);
      st.last_change = change;
      st.last_step_scale = eta;
      violation = candidate_violation;
      const Sweep next = sweep_solution(spec, ws, service);
      if (!next.finite) return Inner::diverged;
      merit0 = st.merit = next.merit;
      if (change < tol_x) return Inner::converged;
    }
    return Inner::budget;
  }

  template <typename Deadline>
  static const Stats& run(const Spec& spec, WS& ws, const Options& opt, Deadline& deadline,
                          bool warm) {
    const ServiceHook service = service_hook(deadline);
    Stats& st = ws.stats;
    st = Stats{};
    st.warm_started = warm;
    st.input_error = validate(spec);
    if (st.input_error == InputError::none && !options_valid(opt))
      st.input_error = InputError::bad_parameter;
    if (st.input_error != InputError::none) {
      st.status = SolveStatus::invalid_input;
      ws.has_solution = false;
      return st;
    }
    // Operating point: the given strategy (the cold start's for a cold
    // start) from x_0. The stiff gains of a plan solved near its penalty cap
    // can turn a small move of x_0 into a rollout that leaves for hundreds of
    // metres (oncoming, T_adv = 2.5 s in SIL: a violation of 1,091 m, then
    // no step inside the trust region); such a strategy is no warm start.
    for (int k = 0; k < K; ++k) ws.alpha[k].setZero();
    if (!warm) cold_start(spec, ws, opt, service);
    constexpr Scalar kAnyChange = std::numeric_limits<Scalar>::infinity();
    Scalar change = Scalar(0);
    bool rolled = rollout(spec, ws, ws.solution, Scalar(0), opt.divergence_bound, kAnyChange,
                          service, change);
    if (warm && (!rolled || change > opt.trust_radius || !multipliers_usable(spec, ws))) {
      st.warm_dropped = true;
      warm = false;
      cold_start(spec, ws, opt, service);
      rolled = rollout(spec, ws, ws.solution, Scalar(0), opt.divergence_bound, kAnyChange, service,
                       change);
    }
    if (!rolled) {
      st.status = SolveStatus::diverged;
      st.stop = StopReason::diverged;
      ws.has_solution = false;
      return st;
    }
    ws.solution = ws.candidate;
    ws.stages_match_solution = true;
    for (auto& v : ws.row_violation) v = std::numeric_limits<Scalar>::infinity();
    ws.best_violation = std::numeric_limits<Scalar>::infinity();
    if (!warm) reset_penalties(spec, ws, opt);
    ws.damping = Scalar(0);

    SolveStatus status = SolveStatus::max_iterations;
    std::array<Scalar, Spec::kMaxRows> row_now{};
    Scalar violation = max_violation(spec, ws.solution, 1, &row_now).max;
    // The start is an iterate too: a warm re-solve cut short in its first
    // inner solve must not hand out a plan worse than the one it was given
    // (vigil-anytime, intersection at T_adv 1 s, five iterations: rows
    // broken by 8.8e-2 where the shifted plan met them).
    keep_if_best(ws, opt, violation);
    const bool start_met = violation <= opt.tol_constraint;
    // Inexact augmented Lagrangian: while constraints are still far from met,
    // the inner loop stops at a looser trajectory tolerance; only the last
    // solve before success is held to tol_x.
    Scalar tol_inner = opt.tol_x_loose;
    bool stalled_before = false;
    bool polishing = false;
    const int inner_budget = warm ? opt.max_inner_iterations : opt.max_inner_iterations_cold;
    ws.backoff = Scalar(0);
    for (int outer = 0;; ++outer) {
      if (violation <= opt.backoff_below) ws.backoff = opt.constraint_backoff;
      // The LQ step at the solution under this outer iteration's multipliers.
      const bool predictor = outer == 0 && predicts(spec, opt, warm);
      if (predictor) st.predicted = true;
      ws.regularise = !predictor;
      const Sweep start = sweep_solution(spec, ws, service);
      ws.regularise = true;
      if (!start.finite) {
        status = SolveStatus::diverged;
        st.stop = StopReason::diverged;
        break;
      }
      Scalar merit0 = st.merit = start.merit;
      if (outer == 0) ws.best_merit = merit0;  // the best so far is the start
      const Inner inner = inner_solve(spec, ws, opt, deadline, service, merit0, violation,
                                      tol_inner, polishing, inner_budget);
      const auto v = max_violation(spec, ws.solution, 1, &row_now);
      violation = v.max;  // multiplier updates leave the trajectory as it is
      keep_if_best(ws, opt, v.max);
      if (inner == Inner::deadline) {
        status = SolveStatus::deadline;
        st.stop = StopReason::deadline;
        break;
      }
      if (inner == Inner::diverged) {
        status = SolveStatus::diverged;
        st.stop = StopReason::diverged;
        break;
      }
      // A row still violated with its penalty at the cap: the augmented
      // Lagrangian has done all it can, so running out of iterations there
      // is "infeasible" (nothing meeting the constraints was found). Before
      // the cap it is "max_iterations": the budget, not the game, ended it,
      // and max_violation tells whether the plan meets them.
      bool capped = false;
      for (int r = 0; r < spec.num_rows; ++r)
        if (row_now[r] > opt.tol_constraint && ws.mu[r] >= opt.mu_max &&
            !still_shrinking_from_feasible(opt, ws, warm && start_met, r, row_now[r]))
          capped = true;
      if (inner == Inner::budget && st.iterations >= opt.max_iterations) {
        status = capped ? SolveStatus::infeasible : SolveStatus::max_iterations;
        st.stop = StopReason::iteration_budget;
        break;
      }
      if (inner == Inner::stalled) {
        // Twice in a row at the same point: the multipliers are not moving it.
        if (stalled_before) {
          st.stop = StopReason::stalled;
          status =
              v.max > opt.tol_constraint ? SolveStatus::infeasible : SolveStatus::max_iterations;
          break;
        }
        stalled_before = true;
      } else {
        stalled_before = false;
      }
      // Feasible: polish at the same multipliers, also when the inner budget
      // ran out first. Updating them here only moves the iterate off the
      // point it is settling on: at mu = 1e6 a row met to 5e-4 would shift
      // its multiplier by 500 (intersection, T_adv = 0, never settled so).
      if (v.max <= opt.tol_constraint && (inner == Inner::converged || inner == Inner::budget)) {
        if (inner == Inner::converged && tol_inner <= opt.tol_x) {
          status = SolveStatus::converged;
          st.stop = StopReason::converged;
          break;
        }
        tol_inner = opt.tol_x;
        polishing = true;
        continue;
      }
      polishing = false;
      tol_inner =
          std::max(opt.tol_x, std::min(opt.tol_x_loose, opt.inner_tolerance_factor * v.max));
      // At the cap, a row still violated cannot be pushed further.
      if ((capped && inner != Inner::budget) || outer + 1 >= opt.max_outer_iterations) {
        status = SolveStatus::infeasible;
        st.stop =
            capped && inner != Inner::budget ? StopReason::penalty_cap : StopReason::outer_budget;
        break;
      }
      update_multipliers(spec, ws, opt, row_now);
      ++st.outer_iterations;
    }
    finish(spec, ws, opt, status, service);
    return st;
  }

  static bool first_state_violates(const Spec& spec, const Options& opt) {
    for (int r = 0; r < spec.num_rows; ++r)
      if (constraint_value(spec, spec.rows[r], spec.x0).value > opt.tol_constraint) return true;
    return false;
  }

  // Violations count from step 1: x_0 is measured, not planned, so a plan
  // that starts outside a bound and recovers by the next step is feasible
  // (the note initial_state_violates still says it started outside).
  static void finish(const Spec& spec, WS& ws, const Options& opt, SolveStatus status,
                     const ServiceHook& service) {
    Stats& st = ws.stats;
    using Rows = std::array<Scalar, Spec::kMaxRows>;
    const bool have_best = ws.best_violation < std::numeric_limits<Scalar>::infinity() &&
                           strategy_is_finite(ws.best, ws.best_gain);
    // Anything short of success returns the least-violating iterate seen, and
    // a non-finite strategy is never handed out.
    const bool finite = strategy_is_finite(ws.solution, ws.gain);
    if (have_best &&
        (!finite ||
         (status != SolveStatus::converged &&
          excess(opt, ws.best_violation) <
              excess(opt, max_violation(spec, ws.solution, 1, static_cast<Rows*>(nullptr)).max)))) {
      ws.solution = ws.best;
      ws.gain = ws.best_gain;
      st.merit = ws.best_merit;
    } else if (!finite) {
      st.status = SolveStatus::diverged;
      st.max_violation = std::numeric_limits<Scalar>::infinity();
      st.merit = std::numeric_limits<Scalar>::infinity();
      ws.has_solution = false;
      return;
    }
    const auto v = max_violation(spec, ws.solution, 1, static_cast<Rows*>(nullptr));
    st.max_violation = v.max;
    st.worst_row = v.row;
    st.worst_step = v.step;
    if (status == SolveStatus::converged && v.max > opt.tol_constraint)
      status = SolveStatus::infeasible;
    // The least-violating iterate may meet every constraint although the
    // last one did not: a feasible plan in hand is not "infeasible".
    if (status == SolveStatus::infeasible && v.max <= opt.tol_constraint)
      status = SolveStatus::max_iterations;
    // A game that starts outside a constraint and whose plan has not come
    // back inside it has no feasible plan from this x_0 that we found.
    if (first_state_violates(spec, opt)) {
      st.input_error = InputError::initial_state_violates;
      if (status == SolveStatus::max_iterations && v.max > opt.tol_constraint)
        status = SolveStatus::infeasible;
    }
    st.status = status;
    st.cost = game_costs(spec, ws.solution, ws.quad, service);
    ws.has_solution = true;
  }

  // J_i = sum_{k<K} g_i(k, x_k, u_k) + g_i(K, x_K), game terms only (math.md §1).
  // q is scratch (the workspace's quad): too large for an MCU stack. A
  // K-step pass like a rollout, so the caller's service runs in it too.
  static std::array<Scalar, N> game_costs(const Spec& spec, const Trajectory<P>& traj,
                                          QuadraticModel<P>& q, const ServiceHook& service) {
    std::array<Scalar, N> J{};
    using Row = std::array<Scalar, Spec::kMaxRows>;
    for (int k = 0; k <= K; ++k) {
      service.at_step(k);
      quadraticise(spec, k, traj.x[k], k < K ? &traj.u[k] : nullptr,
                   static_cast<const Row*>(nullptr), static_cast<const Row*>(nullptr), Order::value,
                   q);
      for (int i = 0; i < N; ++i) J[i] += q.value[i];
    }
    return J;
  }
};

}  // namespace vigil::planner
