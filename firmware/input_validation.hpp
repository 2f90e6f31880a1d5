#pragma once
// Measured states to the game's x_0, or the first reason not to trust them.
// Nothing rejected here reaches the solver.
#include <cmath>
#include <optional>

#include "firmware/loop_config.hpp"
#include "hal/telemetry.hpp"
#include "hal/vehicle_state.hpp"
#include "planner/core/static_for.hpp"

namespace vigil::firmware {

struct Measured {
  hal::Micros stamp_us = 0;  // oldest stamp among the agents: x_0 is no newer than this
};

// States follow the planner's layout: p_x, p_y, theta, v, then (bicycle6)
// phi and a. Age counts from age_from_us (the instant the state is for: a
// command tick's scheduled time, so a late-served tick judges its data as
// of when it should have run); a stamp after now_us is never trusted.
template <typename P>
std::optional<hal::RejectReason> to_game_state(const hal::VehicleStates& in, hal::Micros now_us,
                                               const LoopConfig& cfg, typename P::State& x0,
                                               Measured& measured, hal::Micros age_from_us,
                                               int agents = P::N) {
  using Scalar = typename P::Scalar;
  using hal::RejectReason;
  if (in.count < agents) return RejectReason::agent_missing;
  std::optional<RejectReason> why;
  hal::Micros oldest = now_us;
  planner::static_for<P::N>([&](auto I) {
    constexpr int i = I, oi = P::state_offset[i], ni = P::state_dim[i];
    if (why || i >= agents) return;
    const hal::AgentState& a = in.agent[i];
    if (!a.valid) return void(why = RejectReason::not_valid);
    if (a.dim != ni) return void(why = RejectReason::wrong_dim);
    for (int s = 0; s < ni; ++s)
      if (!std::isfinite(a.x[s])) return void(why = RejectReason::non_finite);
    const bool position_ok =
        std::fabs(a.x[0]) <= cfg.max_abs_position_m && std::fabs(a.x[1]) <= cfg.max_abs_position_m;
    const bool speed_ok = a.x[3] >= cfg.min_speed_m_s && a.x[3] <= cfg.max_speed_m_s;
    bool steer_ok = true;
    if constexpr (P::has_steering[i]) {
      steer_ok = std::fabs(a.x[P::steering_index[i]]) <= cfg.max_abs_steer_rad &&
                 std::fabs(a.x[5]) <= cfg.max_abs_accel_m_s2;
    }
    if (!position_ok || !speed_ok || !steer_ok) return void(why = RejectReason::out_of_range);
    // A stamp from the future is as untrustworthy as an old one.
    if (a.stamp_us > now_us ||
        (a.stamp_us < age_from_us && age_from_us - a.stamp_us > cfg.max_state_age_us))
      return void(why = RejectReason::stale);
    if (a.stamp_us < oldest) oldest = a.stamp_us;
    for (int s = 0; s < ni; ++s) x0(oi + s) = Scalar(a.x[s]);
  });
  if (why) return why;
  measured.stamp_us = oldest;
  return std::nullopt;
}

template <typename P>
std::optional<hal::RejectReason> to_game_state(const hal::VehicleStates& in, hal::Micros now_us,
                                               const LoopConfig& cfg, typename P::State& x0,
                                               Measured& measured) {
  return to_game_state<P>(in, now_us, cfg, x0, measured, now_us);
}

}  // namespace vigil::firmware
