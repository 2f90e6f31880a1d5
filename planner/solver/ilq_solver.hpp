#pragma once
// ILQGames with an augmented Lagrangian (math.md §5-§7), on a caller-owned
// Workspace. Anytime: the caller's deadline is polled before every iteration
// and line-search trial, and the best iterate so far is always returned.
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/core/status.hpp"
#include "planner/lq/lq_feedback_nash.hpp"
#include "planner/solver/constraint_state.hpp"
#include "planner/solver/game_spec.hpp"
#include "planner/solver/options.hpp"
#include "planner/solver/step_models.hpp"
#include "planner/solver/validate.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::planner {

struct NoDeadline {
  bool expired() const { return false; }
};

template <typename Spec, int MaxMerit = 64>
class IlqSolver {
 public:
  using P = typename Spec::P;
  using Scalar = typename P::Scalar;
  using WS = Workspace<Spec, MaxMerit>;
  using Options = SolverOptions<Scalar>;
  using Stats = SolveStats<Scalar, P::N, MaxMerit>;
  static constexpr int K = P::K, N = P::N;

  // Cold start: zero controls (everyone coasts) and zero multipliers.
  template <typename Deadline = NoDeadline>
  static const Stats& solve(const Spec& spec, WS& ws, const Options& opt, Deadline&& deadline = {}) {
    for (int k = 0; k < K; ++k) {
      ws.solution.u[k].setZero();
      ws.gain[k].setZero();
    }
    for (auto& row : ws.lambda) row.fill(Scalar(0));
    ws.mu.fill(opt.mu_initial);
    return run(spec, ws, opt, deadline, false);
  }

  // Warm start from the solution already in ws, shifted by shift_steps
  // (shift_solution) or not: the previous strategy is rolled out from the
  // new x_0, and multipliers and penalties carry over.
  template <typename Deadline = NoDeadline>
  static const Stats& resolve(const Spec& spec, WS& ws, const Options& opt,
                              Deadline&& deadline = {}) {
    if (!ws.has_solution) return solve(spec, ws, opt, deadline);
    return run(spec, ws, opt, deadline, true);
  }

 private:
  // x_k from x_0 under u_k = ref.u_k - P_k (x_k - ref.x_k) - eta alpha_k.
  // False when the rollout leaves the finite, bounded region.
  static bool rollout(const Spec& spec, const WS& ws, const Trajectory<P>& ref, Scalar eta,
                      Scalar bound, Trajectory<P>& out) {
    out.x[0] = spec.x0;
    for (int k = 0; k < K; ++k) {
      out.u[k] = ref.u[k] - ws.gain[k].lazyProduct(out.x[k] - ref.x[k]) - eta * ws.alpha[k];
      joint_step(spec, out.x[k], out.u[k], out.x[k + 1], static_cast<LinearModel<P>*>(nullptr));
      if (!out.x[k + 1].allFinite() || out.x[k + 1].cwiseAbs().maxCoeff() > bound) return false;
    }
    return true;
  }

  struct Sweep {
    Scalar merit_old;  // merit of traj under the gains it was rolled out with
    Scalar merit_new;  // merit of traj under the new LQ gains
    bool finite;
  };

  // One backward sweep over traj: linearise and quadraticise every step, solve
  // the LQ feedback Nash step into (gain_out, alpha_out), and measure the
  // merit (squared feedback first-order residual, math.md §6.5) under both
  // gain_in (when given) and the new gains. One sweep per line-search trial
  // serves as both the trial's test and, if accepted, the next iteration's
  // backward pass.
  static Sweep sweep(const Spec& spec, WS& ws, const Trajectory<P>& traj,
                     const std::array<Gain<P>, K>* gain_in, std::array<Gain<P>, K>& gain_out,
                     std::array<typename P::Control, K>& alpha_out) {
    quadraticise(spec, K, traj.x[K], static_cast<const typename P::Control*>(nullptr),
                 &ws.lambda[K], &ws.mu, Order::hessian, ws.quad);
    for (int i = 0; i < N; ++i) {
      ws.value.Z[i] = ws.quad.Q[i];
      ws.value.zeta[i] = ws.quad.l[i];
      ws.sensitivity_old[i] = ws.quad.l[i];
      ws.sensitivity_new[i] = ws.quad.l[i];
    }
    Sweep out{Scalar(0), Scalar(0), true};
    typename P::State x_next;
    for (int k = K - 1; k >= 0; --k) {
      joint_step(spec, traj.x[k], traj.u[k], x_next, &ws.lin);
      quadraticise(spec, k, traj.x[k], &traj.u[k], &ws.lambda[k], &ws.mu, Order::hessian,
                   ws.quad);
      ws.quad.R.array() += ws.damping;
      if (gain_in)
        out.merit_old += feedback_gradient_step(ws.lin, ws.quad, (*gain_in)[k], ws.sensitivity_old);
      const auto lq = lq_feedback_nash_step(ws.lin, ws.quad, ws.value, gain_out[k], alpha_out[k]);
      if (lq.regularised) ++ws.stats.regularised_steps;
      if (!gain_out[k].allFinite() || !alpha_out[k].allFinite()) {
        out.finite = false;
        return out;
      }
      out.merit_new += feedback_gradient_step(ws.lin, ws.quad, gain_out[k], ws.sensitivity_new);
    }
    out.finite = std::isfinite(out.merit_new) && (!gain_in || std::isfinite(out.merit_old));
    return out;
  }

  // The LQ step and merit at ws.solution under the current multipliers.
  static Sweep sweep_solution(const Spec& spec, WS& ws) {
    return sweep(spec, ws, ws.solution, static_cast<const std::array<Gain<P>, K>*>(nullptr),
                 ws.gain, ws.alpha);
  }

  static void accept_candidate(WS& ws) {
    swap_trajectories(ws.solution, ws.candidate);
    for (int k = 0; k < K; ++k) {
      ws.gain[k].swap(ws.candidate_gain[k]);
      ws.alpha[k].swap(ws.candidate_alpha[k]);
    }
  }

  // Step by step, so no whole-trajectory temporary lands on the stack.
  static void swap_trajectories(Trajectory<P>& a, Trajectory<P>& b) {
    for (int k = 0; k <= K; ++k) a.x[k].swap(b.x[k]);
    for (int k = 0; k < K; ++k) a.u[k].swap(b.u[k]);
  }

  static Scalar max_change(const Trajectory<P>& a, const Trajectory<P>& b) {
    Scalar d = Scalar(0);
    for (int k = 0; k <= K; ++k) d = std::max(d, (a.x[k] - b.x[k]).cwiseAbs().maxCoeff());
    return d;
  }

  static void keep_if_best(const Spec& spec, WS& ws, Scalar violation) {
    (void)spec;
    if (violation < ws.best_violation) {
      ws.best_violation = violation;
      ws.best = ws.solution;
      ws.best_gain = ws.gain;
    }
  }

  enum class Inner { converged, budget, deadline, diverged };

  // ILQ iterations at fixed multipliers until the trajectory stops moving.
  // On entry ws.gain/ws.alpha hold the LQ step at ws.solution.
  //
  // Step control: a few halvings of the feed-forward first; if the merit
  // still does not fall, the LQ direction itself is poor (far from the
  // equilibrium, strongly coupled players), so the control Hessians are
  // damped (Levenberg-Marquardt on R_ii), which shortens and turns the step,
  // and the LQ step is recomputed at the same point. Success at a full step
  // relaxes the damping again.
  template <typename Deadline>
  static Inner inner_solve(const Spec& spec, WS& ws, const Options& opt, Deadline& deadline,
                           Scalar& merit0, Scalar tol_x) {
    Stats& st = ws.stats;
    for (int it = 0; it < opt.max_inner_iterations; ++it) {
      if (st.iterations >= opt.max_iterations) return Inner::budget;
      if (deadline.expired()) return Inner::deadline;
      ++st.iterations;
      st.merit = merit0;
      st.push_merit(merit0);
      if (merit0 <= opt.tol_merit) return Inner::converged;

      bool accepted = false, finite_any = false;
      for (int attempt = 0; attempt <= opt.max_damping_increases && !accepted; ++attempt) {
        if (attempt > 0) {
          if (deadline.expired()) return Inner::deadline;
          ws.damping = std::max(opt.damping_min, ws.damping * opt.damping_growth);
          ++st.damping_increases;
          const Sweep again = sweep_solution(spec, ws);
          if (!again.finite) return Inner::diverged;
          merit0 = again.merit_new;
        }
        Scalar eta = Scalar(1);
        for (int h = 0; h <= opt.max_halvings; ++h, eta *= Scalar(0.5)) {
          if (h > 0) ++st.backtracks;
          if (deadline.expired()) return Inner::deadline;
          if (!rollout(spec, ws, ws.solution, eta, opt.divergence_bound, ws.candidate)) continue;
          const Sweep trial =
              sweep(spec, ws, ws.candidate, &ws.gain, ws.candidate_gain, ws.candidate_alpha);
          if (!trial.finite) continue;
          finite_any = true;
          if (trial.merit_old < merit0) {
            accepted = true;
            const Scalar change = max_change(ws.candidate, ws.solution);
            accept_candidate(ws);
            merit0 = trial.merit_new;
            if (eta == Scalar(1)) ws.damping /= opt.damping_growth;
            if (ws.damping < opt.damping_min) ws.damping = Scalar(0);
            if (change < tol_x && eta == Scalar(1)) return Inner::converged;
            break;
          }
        }
      }
      if (!finite_any) return Inner::diverged;
      if (!accepted) {
        // No decrease at any step or damping: the iterate is as good as this
        // linearisation can make it. Stop rather than wander.
        ++st.line_search_failures;
        return Inner::converged;
      }
    }
    return Inner::budget;
  }

  template <typename Deadline>
  static const Stats& run(const Spec& spec, WS& ws, const Options& opt, Deadline& deadline,
                          bool warm) {
    Stats& st = ws.stats;
    st = Stats{};
    st.warm_started = warm;
    st.input_error = validate(spec);
    if (st.input_error != InputError::none) {
      st.status = SolveStatus::invalid_input;
      ws.has_solution = false;
      return st;
    }
    // Operating point: the given strategy (zero for a cold start) from x_0.
    for (int k = 0; k < K; ++k) ws.alpha[k].setZero();
    ws.candidate.x[0] = spec.x0;
    if (!rollout(spec, ws, ws.solution, Scalar(0), opt.divergence_bound, ws.candidate)) {
      st.status = SolveStatus::diverged;
      ws.has_solution = false;
      return st;
    }
    ws.solution = ws.candidate;
    for (auto& v : ws.row_violation) v = std::numeric_limits<Scalar>::infinity();
    ws.best_violation = std::numeric_limits<Scalar>::infinity();
    if (!warm) ws.mu.fill(opt.mu_initial);
    ws.damping = Scalar(0);

    const bool starts_violated = first_state_violates(spec, opt);
    SolveStatus status = SolveStatus::max_iterations;
    std::array<Scalar, Spec::kMaxRows> row_now{};
    // Inexact augmented Lagrangian: while constraints are still far from met,
    // the inner loop stops at a looser trajectory tolerance; only the last
    // solve before success is held to tol_x.
    Scalar tol_inner = opt.tol_x_loose;
    for (int outer = 0;; ++outer) {
      // The LQ step at the solution under this outer iteration's multipliers.
      const Sweep start = sweep_solution(spec, ws);
      if (!start.finite) {
        status = SolveStatus::diverged;
        break;
      }
      Scalar merit0 = start.merit_new;
      const Inner inner = inner_solve(spec, ws, opt, deadline, merit0, tol_inner);
      const auto v = max_violation(spec, ws.solution, 0, &row_now);
      keep_if_best(spec, ws, v.max);
      if (inner == Inner::deadline) { status = SolveStatus::deadline; break; }
      if (inner == Inner::diverged) { status = SolveStatus::diverged; break; }
      if (inner == Inner::budget && st.iterations >= opt.max_iterations) {
        status = SolveStatus::max_iterations;
        break;
      }
      if (inner == Inner::converged && v.max <= opt.tol_constraint) {
        if (tol_inner <= opt.tol_x) {
          status = SolveStatus::converged;
          break;
        }
        tol_inner = opt.tol_x;  // feasible: polish at the same multipliers
        continue;
      }
      tol_inner = std::max(opt.tol_x, std::min(opt.tol_x_loose, Scalar(0.1) * v.max));
      if (starts_violated) { status = SolveStatus::infeasible; break; }
      // At the cap, a row still violated cannot be pushed further.
      bool capped = false;
      for (int r = 0; r < spec.num_rows; ++r)
        if (row_now[r] > opt.tol_constraint && ws.mu[r] >= opt.mu_max) capped = true;
      if ((capped && inner == Inner::converged) || outer + 1 >= opt.max_outer_iterations) {
        status = SolveStatus::infeasible;
        break;
      }
      update_multipliers(spec, ws, opt, row_now);
      ++st.outer_iterations;
    }
    finish(spec, ws, opt, status);
    return st;
  }

  static bool first_state_violates(const Spec& spec, const Options& opt) {
    for (int r = 0; r < spec.num_rows; ++r)
      if (constraint_value(spec, spec.rows[r], spec.x0).value > opt.tol_constraint) return true;
    return false;
  }

  static void finish(const Spec& spec, WS& ws, const Options& opt, SolveStatus status) {
    Stats& st = ws.stats;
    // Anything short of success returns the least-violating iterate seen.
    if (status != SolveStatus::converged && ws.best_violation < std::numeric_limits<Scalar>::infinity()) {
      const auto now = max_violation(spec, ws.solution, 0,
                                     static_cast<std::array<Scalar, Spec::kMaxRows>*>(nullptr));
      if (ws.best_violation < now.max) {
        ws.solution = ws.best;
        ws.gain = ws.best_gain;
      }
    }
    const auto v = max_violation(spec, ws.solution, 0,
                                 static_cast<std::array<Scalar, Spec::kMaxRows>*>(nullptr));
    st.max_violation = v.max;
    st.worst_row = v.row;
    st.worst_step = v.step;
    if (status == SolveStatus::converged && v.max > opt.tol_constraint)
      status = SolveStatus::infeasible;
    if (first_state_violates(spec, opt)) st.input_error = InputError::initial_state_violates;
    st.status = status;
    st.cost = game_costs(spec, ws.solution, ws.quad);
    ws.has_solution = true;
  }

 public:
  // J_i = sum_{k<K} g_i(k, x_k, u_k) + g_i(K, x_K), game terms only (math.md §1).
  // q is scratch (the workspace's quad): too large for an MCU stack.
  static std::array<Scalar, N> game_costs(const Spec& spec, const Trajectory<P>& traj,
                                          QuadraticModel<P>& q) {
    std::array<Scalar, N> J{};
    using Row = std::array<Scalar, Spec::kMaxRows>;
    for (int k = 0; k <= K; ++k) {
      quadraticise(spec, k, traj.x[k], k < K ? &traj.u[k] : nullptr,
                   static_cast<const Row*>(nullptr), static_cast<const Row*>(nullptr),
                   Order::value, q);
      for (int i = 0; i < N; ++i) J[i] += q.value[i];
    }
    return J;
  }
};

}  // namespace vigil::planner
