#pragma once
// scenarios.md §1: two cars on a two-lane road, the other one oncoming.
#include <cmath>

#include "planner/dynamics/bicycle6.hpp"
#include "planner/dynamics/players.hpp"
#include "planner/scenarios/scenario_building.hpp"

namespace vigil::planner::scenario {

template <typename Scalar, int K = 150>
using OncomingPlayers = Players<Scalar, K, Bicycle6<Scalar>, Bicycle6<Scalar>>;

template <typename Scalar, int K = 150>
using OncomingSpec = GameSpec<OncomingPlayers<Scalar, K>>;

// adversarial_steps: the other car's window [0, T_adv) in steps (steps_before).
template <typename Scalar, int K = 150>
OncomingSpec<Scalar, K> oncoming(int adversarial_steps) {
  using S = Scalar;
  OncomingSpec<Scalar, K> g;
  g.dt_s = S(0.1);
  g.names = {"ego", "oncoming"};
  std::get<0>(g.models).wheelbase_m = S(4);
  std::get<1>(g.models).wheelbase_m = S(4);
  const S pi = S(3.14159265358979323846);
  g.x0 << S(1.5), S(-15), S(0), S(3.1), S(0), S(0),  //
      S(-1.5), S(15), pi, S(3.1), S(0), S(0);
  set_lane(g, 0, {{1.5, -1000}, {1.5, 1000}}, S(2.5));
  set_lane(g, 1, {{-1.5, 1000}, {-1.5, -1000}}, S(2.5));

  add_term(g, TermKind::lane_centre, 0, S(10));
  add_term(g, TermKind::speed, 0, S(10), S(3));
  add_term(g, TermKind::lane_centre, 1, S(10));
  add_term(g, TermKind::speed, 1, S(5), S(3));
  g.input_weight << S(50), S(50), S(50), S(50);
  add_adversarial_phase(g, 1, 0, S(100), S(100), S(5));

  add_row(g, RowKind::proximity, 0, S(5), 1);
  for (int i = 0; i < 2; ++i) add_conduct_rows(g, i, S(0), S(10), S(0.6));
  set_adversarial_steps(g, adversarial_steps);
  g.anchor = WindowAnchor::relative;
  return g;
}

}  // namespace vigil::planner::scenario
