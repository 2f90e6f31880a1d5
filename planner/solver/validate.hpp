#pragma once
// Checks a game before it is solved; a rejected game never reaches the
// iteration (status invalid_input with the reason).
#include <cmath>
#include <tuple>

#include "planner/core/static_for.hpp"
#include "planner/core/status.hpp"
#include "planner/solver/game_spec.hpp"
#include "planner/solver/options.hpp"

namespace vigil::planner {

template <typename Spec>
InputError validate(const Spec& spec) {
  using Scalar = typename Spec::Scalar;
  using P = typename Spec::P;
  if (!spec.x0.allFinite()) return InputError::non_finite_state;
  if (!(spec.dt_s > Scalar(0)) || !std::isfinite(spec.dt_s)) return InputError::bad_parameter;
  if (spec.discretisation.substeps < 1 || spec.discretisation.substeps > 16)
    return InputError::bad_parameter;
  if (!spec.input_weight.allFinite() || (spec.input_weight.array() < Scalar(0)).any())
    return InputError::bad_parameter;
  // The regularisation damps the step; a negative one would undo the
  // curvature it is added to.
  if (!(spec.state_regularisation >= Scalar(0)) || !std::isfinite(spec.state_regularisation) ||
      !(spec.control_regularisation >= Scalar(0)) || !std::isfinite(spec.control_regularisation))
    return InputError::bad_parameter;
  if (spec.num_terms < 0 || spec.num_terms > Spec::kMaxTerms || spec.num_rows < 0 ||
      spec.num_rows > Spec::kMaxRows)
    return InputError::bad_parameter;
  // R_ii + regularisation must be positive for every player's best response to exist.
  if (((spec.input_weight.array() + spec.control_regularisation) <= Scalar(0)).any())
    return InputError::bad_parameter;
  bool models_ok = true;
  static_for<P::N>([&](auto I) { models_ok = models_ok && std::get<I>(spec.models).valid(); });
  if (!models_ok) return InputError::bad_parameter;
  for (int i = 0; i < P::N; ++i) {
    if (!spec.lanes[i].valid()) return InputError::bad_lane;
    const Window w = spec.window[i];
    if (w.begin < 0 || w.end < w.begin || w.end > P::K) return InputError::bad_window;
  }
  if (spec.window[0].end != spec.window[0].begin) return InputError::bad_window;  // ego has none
  for (int t = 0; t < spec.num_terms; ++t) {
    const auto& term = spec.terms[t];
    if (term.player < 0 || term.player >= P::N) return InputError::bad_parameter;
    const bool pair = term.kind == TermKind::proximity || term.kind == TermKind::adversarial;
    if (pair && (term.other < 0 || term.other >= P::N || term.other == term.player))
      return InputError::bad_parameter;
    if (term.kind == TermKind::state_ref &&
        (term.state_index < 0 || term.state_index >= P::state_dim[term.player]))
      return InputError::bad_parameter;
    if (!(term.weight >= Scalar(0)) || !std::isfinite(term.weight) || !std::isfinite(term.ref))
      return InputError::bad_parameter;
  }
  for (int r = 0; r < spec.num_rows; ++r) {
    const auto& row = spec.rows[r];
    if (row.owner < 0 || row.owner >= P::N || !std::isfinite(row.bound))
      return InputError::bad_parameter;
    if (row.kind == RowKind::proximity &&
        (row.other < 0 || row.other >= P::N || row.other == row.owner))
      return InputError::bad_parameter;
    if ((row.kind == RowKind::steer_min || row.kind == RowKind::steer_max) &&
        !P::has_steering[row.owner])
      return InputError::bad_parameter;
    // The row is the bound the solve enforces; the lane's half width is
    // what a solution file and the SIL report as that bound. One number.
    if (row.kind == RowKind::lane && row.bound != spec.lanes[row.owner].half_width_m)
      return InputError::bad_lane;
  }
  return InputError::none;
}

// The iteration's own settings: counts that can run, positive tolerances
// and penalties, growth factors above 1. A NaN anywhere fails.
template <typename Scalar>
bool options_valid(const SolverOptions<Scalar>& o) {
  const auto positive = [](Scalar v) { return v > Scalar(0) && std::isfinite(v); };
  const auto non_negative = [](Scalar v) { return v >= Scalar(0) && std::isfinite(v); };
  return o.max_iterations >= 0 && o.max_inner_iterations >= 1 && o.max_inner_iterations_cold >= 1 &&
         o.max_outer_iterations >= 1 && o.max_halvings >= 0 && o.max_damping_increases >= 0 &&
         positive(o.damping_min) && positive(o.damping_growth) && o.damping_growth > Scalar(1) &&
         o.trust_radius > Scalar(0) && non_negative(o.step_violation_slack) &&
         positive(o.step_violation_factor) && o.step_violation_factor >= Scalar(1) &&
         positive(o.tol_x) && positive(o.polish_step_floor) && o.polish_step_floor <= Scalar(1) &&
         positive(o.tol_x_loose) && non_negative(o.tol_merit) && non_negative(o.tol_constraint) &&
         non_negative(o.constraint_backoff) && non_negative(o.backoff_below) &&
         positive(o.inner_tolerance_factor) && positive(o.mu_initial) &&
         positive(o.mu_initial_own) && positive(o.mu_growth) && o.mu_growth > Scalar(1) &&
         positive(o.mu_max) && o.mu_max >= o.mu_initial && o.mu_max >= o.mu_initial_own &&
         positive(o.violation_shrink) && o.violation_shrink <= Scalar(1) &&
         positive(o.divergence_bound) && non_negative(o.settle_rate_per_s);
}

}  // namespace vigil::planner
