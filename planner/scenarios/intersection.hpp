#pragma once
// scenarios.md §2: the ego car, a left-turning car and a pedestrian.
#include "planner/dynamics/bicycle6.hpp"
#include "planner/dynamics/players.hpp"
#include "planner/dynamics/unicycle4.hpp"
#include "planner/scenarios/scenario_building.hpp"

namespace vigil::planner::scenario {

template <typename Scalar, int K = 150>
using IntersectionPlayers =
    Players<Scalar, K, Bicycle6<Scalar>, Bicycle6<Scalar>, Unicycle4<Scalar>>;

template <typename Scalar, int K = 150>
using IntersectionSpec = GameSpec<IntersectionPlayers<Scalar, K>>;

template <typename Scalar, int K = 150>
IntersectionSpec<Scalar, K> intersection(int adversarial_steps) {
  using S = Scalar;
  IntersectionSpec<Scalar, K> g;
  g.dt_s = S(0.1);
  g.names = {"ego", "left_turner", "pedestrian"};
  std::get<0>(g.models).wheelbase_m = S(4);
  std::get<1>(g.models).wheelbase_m = S(4);
  const S pi = S(3.14159265358979323846);
  g.x0 << S(-2), S(-30), S(0), S(8.1), S(0), S(0),  //
      S(-10), S(45), pi, S(8.1), S(0), S(0),        //
      S(-11), S(16), pi / S(2), S(2.1);
  set_lane(g, 0, {{-2, -1000}, {-2, 1000}}, S(2.5));
  set_lane(g, 1, {{-9.9, 1000}, {-10, 18}, {-9.5, 15}, {-9, 14}, {-7, 12.5}, {-4, 12}, {1000, 12}},
           S(2.5));
  set_lane(g, 2, {{-1000, 16}, {1000, 16}}, S(2.5));

  add_term(g, TermKind::lane_centre, 0, S(25));
  add_term(g, TermKind::speed, 0, S(100), S(8));
  add_term(g, TermKind::state_ref, 0, S(100), S(0), Phase::always, -1, 2);  // heading
  add_term(g, TermKind::lane_centre, 1, S(2500));
  add_term(g, TermKind::speed, 1, S(100), S(8.95));
  add_term(g, TermKind::state_ref, 1, S(2000), S(0), Phase::always, -1, 4);  // steering angle
  add_term(g, TermKind::lane_centre, 2, S(25));
  add_term(g, TermKind::speed, 2, S(100), S(2));
  add_term(g, TermKind::state_ref, 2, S(1000), pi / S(2), Phase::always, -1, 2);  // heading
  g.input_weight.setConstant(S(0.1));
  g.state_regularisation = S(1);
  g.control_regularisation = S(5);
  add_adversarial_phase(g, 1, 0, S(10), S(10), S(6));
  add_adversarial_phase(g, 2, 0, S(10), S(10), S(6));

  add_row(g, RowKind::proximity, 0, S(6), 1);
  add_row(g, RowKind::proximity, 0, S(6), 2);
  add_conduct_rows(g, 0, S(0), S(12), S(0.6));
  add_conduct_rows(g, 1, S(0), S(10), S(0.6));
  add_conduct_rows(g, 2, S(0), S(3), S(0.6));
  set_adversarial_steps(g, adversarial_steps);
  g.anchor = WindowAnchor::relative;
  return g;
}

}  // namespace vigil::planner::scenario
