#pragma once
// What the other road users do if nobody is hostile: each keeps its own lane
// at a given speed, slower in the lane's bends (lane_keeping.hpp,
// lane_bends.hpp). The kinematic plant drives its
// cooperative agents so, the firmware predicts the others so when it judges
// a plan the game could not make feasible, and a cold solve can start from
// the others doing so (ColdStart::others_keep_lanes).
#include <array>
#include <cmath>

#include "planner/control/lane_bends.hpp"
#include "planner/control/lane_keeping.hpp"
#include "planner/core/static_for.hpp"
#include "planner/solver/deadline.hpp"
#include "planner/solver/step_models.hpp"

namespace vigil::planner::control {

// The bends of every player's lane in `spec`.
template <typename Spec>
using GameLaneBends = std::array<LaneBends<typename Spec::Scalar, Spec::Lane::kMaxPoints>, Spec::N>;

template <typename Spec>
GameLaneBends<Spec> lane_bends_of(const Spec& spec) {
  GameLaneBends<Spec> out;
  for (int i = 0; i < Spec::N; ++i) out[i] = LaneBends(spec.lanes[i]);
  return out;
}

// Player I's lane-keeping controls at its state xi, toward speed v_ref (m/s);
// a car slows for its lane's bends and steers into them (`bends`, of
// spec.lanes[I]).
template <int I, typename Spec>
typename Spec::P::template Model<I>::Control keep_lane_control(
    const Spec& spec, const typename Spec::P::template Model<I>::State& xi, double v_ref_m_s,
    const LaneBends<typename Spec::Scalar, Spec::Lane::kMaxPoints>& bends) {
  using M = typename Spec::P::template Model<I>;
  using Scalar = typename Spec::Scalar;
  const double px = double(xi(0)), py = double(xi(1)), v = double(xi(3));
  const LaneError e = lane_error(spec.lanes[I], px, py, double(xi(2)));
  const LaneKeepingGains g;
  CarCommand c;
  if constexpr (M::kHasSteering) {
    const double s = arc_length_m(spec.lanes[I], px, py);
    const double wheelbase_m = double(std::get<I>(spec.models).wheelbase_m);
    // A servo lag (0.3 s) early, as the SIL's drivers do.
    const double phi_ff = std::atan(wheelbase_m * bends.curvature_1_m(s + 0.3 * v));
    c = keep_lane_car(e, v, double(xi(M::kSteeringIndex)), double(xi(5)),
                      bends.speed_cap_m_s(s, v_ref_m_s), g, phi_ff);
  } else {
    c = keep_lane_walker(e, v, v_ref_m_s, g);
  }
  typename M::Control u;
  u << Scalar(c.steer_rate_rad_s), Scalar(c.jerk_m_s3);
  return u;
}

// x[0..steps] from spec.x0 with every player but the ego keeping its lane at
// the speed it has at x0 (slower in the lane's bends), and the ego settling
// at ego_settle_rate_per_s (its model's settling_gain; 0 holds its controls
// at zero). Same steps and integrator as the game. `service` is called as in
// a solver rollout (a firmware serves its command ticks there).
template <typename Spec, typename Traj>
void predict_benign(const Spec& spec, int steps, typename Spec::Scalar ego_settle_rate_per_s,
                    Traj& out, const ServiceHook& service = {}) {
  using P = typename Spec::P;
  using Ego = typename P::template Model<0>;
  const auto ego_gain = Ego::settling_gain(ego_settle_rate_per_s);
  const GameLaneBends<Spec> bends = lane_bends_of(spec);
  out.x[0] = spec.x0;
  for (int k = 0; k < steps; ++k) {
    service.at_step(k);
    static_for<P::N>([&](auto I) {
      constexpr int i = I, oi = P::state_offset[i], ci = P::control_offset[i];
      using M = typename P::template Model<i>;
      const auto xi = out.x[k].template segment<M::kStates>(oi);
      if constexpr (i == 0)
        out.u[k].template segment<M::kControls>(ci) = -ego_gain * xi;
      else
        out.u[k].template segment<M::kControls>(ci) =
            keep_lane_control<i>(spec, xi, double(spec.x0(oi + 3)), bends[i]);
    });
    joint_step(spec, out.x[k], out.u[k], out.x[k + 1], static_cast<LinearModel<P>*>(nullptr));
  }
}

}  // namespace vigil::planner::control
