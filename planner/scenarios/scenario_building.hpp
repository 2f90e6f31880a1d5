#pragma once
// Small helpers that keep the scenario headers reading like the tables of
// scenarios.md.
#include <cstdint>
#include <initializer_list>
#include <utility>

#include "planner/solver/game_spec.hpp"

namespace vigil::planner::scenario {

template <typename Spec>
void set_lane(Spec& spec, int player, std::initializer_list<std::pair<double, double>> pts,
              typename Spec::Scalar half_width_m) {
  using Scalar = typename Spec::Scalar;
  auto& lane = spec.lanes[player];
  lane.count = 0;
  for (const auto& p : pts) {
    if (lane.count >= Spec::Lane::kMaxPoints) break;
    lane.points[lane.count++] << Scalar(p.first), Scalar(p.second);
  }
  lane.half_width_m = half_width_m;
}

template <typename Spec>
void add_term(Spec& spec, TermKind kind, int player, typename Spec::Scalar weight,
              typename Spec::Scalar ref = 0, Phase phase = Phase::always, int other = -1,
              int state_index = 0) {
  CostTerm<typename Spec::Scalar> t;
  t.kind = kind;
  t.phase = phase;
  t.player = std::int8_t(player);
  t.other = std::int8_t(other);
  t.state_index = std::int8_t(state_index);
  t.weight = weight;
  t.ref = ref;
  spec.add_term(t);
}

template <typename Spec>
void add_row(Spec& spec, RowKind kind, int owner, typename Spec::Scalar bound, int other = -1) {
  ConstraintRow<typename Spec::Scalar> r;
  r.kind = kind;
  r.owner = std::int8_t(owner);
  r.other = std::int8_t(other);
  r.bound = bound;
  spec.add_row(r);
}

// The defensive-driving pair of §4: player i pulled toward `toward` inside
// its window, kept d_prox away from it outside.
template <typename Spec>
void add_adversarial_phase(Spec& spec, int i, int toward, typename Spec::Scalar w_adv,
                           typename Spec::Scalar w_coop, typename Spec::Scalar d_prox_m) {
  add_term(spec, TermKind::adversarial, i, w_adv, 0, Phase::adversarial, toward);
  add_term(spec, TermKind::proximity, i, w_coop, d_prox_m, Phase::cooperative, toward);
}

// Lane, speed range and (cars) steering range rows for one player.
template <typename Spec>
void add_conduct_rows(Spec& spec, int i, typename Spec::Scalar v_min, typename Spec::Scalar v_max,
                      typename Spec::Scalar phi_max_rad) {
  add_row(spec, RowKind::lane, i, spec.lanes[i].half_width_m);
  add_row(spec, RowKind::speed_min, i, v_min);
  add_row(spec, RowKind::speed_max, i, v_max);
  if (Spec::P::has_steering[i]) {
    add_row(spec, RowKind::steer_min, i, phi_max_rad);
    add_row(spec, RowKind::steer_max, i, phi_max_rad);
  }
}

template <typename Spec>
void set_adversarial_steps(Spec& spec, int adversarial_steps) {
  for (int i = 1; i < Spec::N; ++i) spec.window[i] = Window{0, adversarial_steps};
}

}  // namespace vigil::planner::scenario
