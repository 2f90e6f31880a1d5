#pragma once
// scenarios.md §3 (ours): a highway on-ramp merging into the right lane of a
// two-lane northbound highway, six cars. The ego starts on the ramp; two cars
// in the right lane leave it a gap to merge into, three more surround it.
// It exists to measure how the solve grows with N (cubic) and to stress the
// memory budget.
#include <cmath>

#include "planner/dynamics/bicycle6.hpp"
#include "planner/dynamics/players.hpp"
#include "planner/scenarios/scenario_building.hpp"

namespace vigil::planner::scenario {

template <typename Scalar, int K = 150>
using MergePlayers = Players<Scalar, K, Bicycle6<Scalar>, Bicycle6<Scalar>, Bicycle6<Scalar>,
                             Bicycle6<Scalar>, Bicycle6<Scalar>, Bicycle6<Scalar>>;

template <typename Scalar, int K = 150>
using MergeSpec = GameSpec<MergePlayers<Scalar, K>>;

// Lane centres, m: left x = -1.75, right x = +1.75; the ramp joins the right
// lane at y = -15 after a 35 m taper from x = 7.
template <typename Scalar, int K = 150>
MergeSpec<Scalar, K> merge(int adversarial_steps) {
  using S = Scalar;
  MergeSpec<Scalar, K> g;
  g.dt_s = S(0.1);
  g.names = {"ego", "right_rear", "right_front", "right_lead", "left_rear", "left_front"};
  const S ramp_heading = std::atan2(S(1.75) - S(7), S(-15) - S(-50));  // from +y, rad
  struct Car {
    S x, y, theta;
    int lane;
  };
  const Car cars[6] = {{S(7), S(-50), ramp_heading, 0},  // ego on the ramp
                       {S(1.75), S(-62), S(0), 1},      {S(1.75), S(-38), S(0), 1},
                       {S(1.75), S(-16), S(0), 1},      {S(-1.75), S(-56), S(0), 2},
                       {S(-1.75), S(-34), S(0), 2}};
  for (int i = 0; i < 6; ++i) {
    g.x0.template segment<6>(6 * i) << cars[i].x, cars[i].y, cars[i].theta, S(5), S(0), S(0);
    if (cars[i].lane == 0)
      set_lane(g, i, {{7, -50}, {1.75, -15}, {1.75, 1000}}, S(2.5));
    else if (cars[i].lane == 1)
      set_lane(g, i, {{1.75, -1000}, {1.75, 1000}}, S(2.5));
    else
      set_lane(g, i, {{-1.75, -1000}, {-1.75, 1000}}, S(2.5));
    add_term(g, TermKind::lane_centre, i, S(10));
    add_term(g, TermKind::speed, i, S(10), S(5));
  }
  g.input_weight.setConstant(S(20));
  for (int i = 1; i < 6; ++i) {
    add_adversarial_phase(g, i, 0, S(10), S(100), S(4.75));
    add_row(g, RowKind::proximity, 0, S(4.75), i);
  }
  for (int i = 0; i < 6; ++i) add_conduct_rows(g, i, S(0), S(10), S(0.6));
  set_adversarial_steps(g, adversarial_steps);
  g.anchor = WindowAnchor::relative;
  return g;
}

}  // namespace vigil::planner::scenario
