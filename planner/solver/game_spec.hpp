#pragma once
// Everything that defines one game (math.md §1-§5) as plain fixed-size data:
// players' models, initial state, lanes, cost terms, constraint rows and the
// adversarial windows. Scenarios fill it in; the solver only reads it.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "planner/costs/polyline.hpp"
#include "planner/dynamics/integrator.hpp"

namespace vigil::planner {

enum class TermKind : std::uint8_t {
  lane_centre,  // 1/2 w d_l(p)^2
  speed,        // 1/2 w (v - ref)^2
  state_ref,    // 1/2 w (x_s - ref)^2 on one state entry of the owner (heading, steering, ...)
  proximity,    // 1/2 w max(0, ref - |p_i - p_j|)^2, ref = d_prox m
  adversarial,  // 1/2 w |p_i - p_j|^2: pulls player i toward j
};

// When a term counts (math.md §4): `adversarial` steps are those inside the
// owner's window [begin, end), `cooperative` steps are those outside it.
enum class Phase : std::uint8_t { always, adversarial, cooperative };

template <typename Scalar>
struct CostTerm {
  TermKind kind = TermKind::speed;
  Phase phase = Phase::always;
  std::int8_t player = 0;       // owner: whose cost this is
  std::int8_t other = -1;       // the other player of a pair term
  std::int8_t state_index = 0;  // for state_ref: index within the owner's state
  Scalar weight = Scalar(0);
  Scalar ref = Scalar(0);
};

enum class RowKind : std::uint8_t { proximity, lane, speed_min, speed_max, steer_min, steer_max };

// One constraint c(x) <= 0 owned by `owner` (math.md §5), enforced at every
// step k = 1..K with its own multiplier per step.
template <typename Scalar>
struct ConstraintRow {
  RowKind kind = RowKind::speed_max;
  std::int8_t owner = 0;
  std::int8_t other = -1;  // proximity: the player kept away from
  // d_prox m, v_min/v_max m/s, phi_max rad; lane: d_lane m from the centre line
  Scalar bound = Scalar(0);
};

// Steps [begin, end) of a player's adversarial phase.
struct Window {
  int begin = 0;
  int end = 0;
  bool contains(int k) const { return k >= begin && k < end; }
};

// Relative windows keep their place in each solve's horizon; absolute ones
// are fixed in world time and move toward 0 as the horizon advances (§7).
enum class WindowAnchor : std::uint8_t { relative, absolute };

template <typename PlayersT>
struct GameSpec {
  using P = PlayersT;
  using Scalar = typename P::Scalar;
  static constexpr int N = P::N;
  static constexpr int kMaxTerms = 8 * N;
  static constexpr int kMaxRows = 6 * N;
  using Lane = Polyline<Scalar>;

  Scalar dt_s = Scalar(0.1);
  Discretisation discretisation{};
  typename P::ModelTuple models{};
  typename P::State x0 = P::State::Zero();
  std::array<Lane, N> lanes{};
  std::array<CostTerm<Scalar>, kMaxTerms> terms{};
  int num_terms = 0;
  std::array<ConstraintRow<Scalar>, kMaxRows> rows{};
  int num_rows = 0;
  std::array<Window, N> window{};  // adversarial phase per player; the ego's stays empty
  WindowAnchor anchor = WindowAnchor::relative;
  typename P::Control input_weight = P::Control::Zero();  // diagonal of R_ii, joint order
  // Added to every player's Hessians only: it damps the LQ step and is not part of J_i.
  Scalar state_regularisation = Scalar(0);
  Scalar control_regularisation = Scalar(0);
  std::array<const char*, N> names{};

  bool add_term(const CostTerm<Scalar>& t) {
    if (num_terms >= kMaxTerms) return false;
    terms[num_terms++] = t;
    return true;
  }
  bool add_row(const ConstraintRow<Scalar>& r) {
    if (num_rows >= kMaxRows) return false;
    rows[num_rows++] = r;
    return true;
  }
};

// The reference speed of a player's speed term (m/s), 0 when it has none.
template <typename Spec>
typename Spec::Scalar speed_reference(const Spec& spec, int player) {
  for (int t = 0; t < spec.num_terms; ++t)
    if (spec.terms[t].kind == TermKind::speed && spec.terms[t].player == player)
      return spec.terms[t].ref;
  return typename Spec::Scalar(0);
}

// Seconds to steps at the edge: a step k is adversarial when k dt < T (§4),
// so the window [0, T) covers ceil(T / dt) steps. Returns -1 for T < 0.
template <typename Scalar>
int steps_before(Scalar t_s, Scalar dt_s) {
  if (!(t_s >= Scalar(0))) return -1;
  const Scalar q = t_s / dt_s;
  if (!(q < Scalar(1e8))) return 100000000;  // beyond any horizon: a bad window, not UB
  int k = int(q);
  // k dt < T, with a relative tolerance so that 2.5 / 0.1 counts 25 steps.
  if (Scalar(k) < q - Scalar(1e-9) * (Scalar(1) + q)) ++k;
  return k;
}

}  // namespace vigil::planner
