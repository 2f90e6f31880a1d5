#pragma once
// Rates, budgets and bounds of the planner loop. Times in µs at this edge;
// the planner itself counts steps.
#include <cstdint>

#include "hal/clock.hpp"

namespace vigil::firmware {

// The bodies the loop keeps apart (firmware/body_clearance.hpp), as the
// SIL's models have them (sim_mujoco/models/car.xml, pedestrian.xml).
struct BodyGeometry {
  double car_rear_overhang_m = 0.3;  // behind the rear axle, the car's reference point
  double car_length_m = 4.6;
  double car_width_m = 1.8;
  double pedestrian_radius_m = 0.3;
};

struct LoopConfig {
  hal::Micros replan_period_us = 100000;  // one planner step (dt = 0.1 s) per cycle
  hal::Micros command_period_us =
      10000;  // the feedback law u_k - P_k (x - x_k) is applied this often
  // The solve stops this long after the cycle starts; its plan is released
  // (executed) from that instant, so what runs does not depend on how fast
  // the solve happened to be (logical execution time).
  hal::Micros solve_budget_us = 60000;
  hal::Micros max_state_age_us = 50000;  // older measurements are rejected as stale
  int max_fallback_cycles = 5;  // consecutive cycles without a usable plan before SAFE_STOP
  int max_iterations = 400;     // solver budget per cycle, besides the deadline
  // An infeasible plan replaces the executed one unless its max violation
  // is worse by more than this (m, m/s, rad).
  double infeasible_margin = 0.05;
  // An unconverged plan is refused when one of the ego's lane, speed or
  // steering rows is violated by more than this (m, m/s, rad) beyond what
  // the measured state already violates.
  double conduct_tolerance = 0.05;
  // ... and when, within this look-ahead, it comes closer to another road
  // user's benign prediction than their proximity row asks (firmware/
  // benign_clearance.hpp); the same tolerance applies (m).
  hal::Micros clearance_lookahead_us = 5000000;
  // Every plan, converged or not, is refused when within the time the loop
  // would take to stop the ego's body comes closer than this to another
  // road user's body on its benign prediction (firmware/body_clearance.hpp).
  BodyGeometry bodies{};
  double body_margin_m = 0.5;

  // Actuator limits on the commanded inputs (the planner's R keeps plans
  // well inside them; an infeasible or unconverged one may not).
  double max_steer_rate_rad_s = 1.0;
  double max_jerk_m_s3 = 10.0;

  // Minimal-risk manoeuvre: brake in lane, bounded deceleration and jerk,
  // and stop this far from the lane's centre line on the side away from the
  // nearest other road user (0: on the centre line). It must be inside the
  // ego's lane row (init refuses it otherwise).
  double safe_stop_decel_m_s2 = 3.0;
  double safe_stop_jerk_m_s3 = 10.0;
  double safe_stop_offset_m = 1.5;

  // Physical envelope of a believable measured state.
  double max_abs_position_m = 1e5;
  double max_speed_m_s = 60.0;
  double min_speed_m_s = -5.0;
  double max_abs_steer_rad = 1.0;
  double max_abs_accel_m_s2 = 20.0;
};

enum class ConfigError : std::uint8_t {
  none,
  zero_period,
  command_not_divisor,
  budget_too_long,
  bad_bound,
  stop_offset_outside_lane
};

// The replan period must be a whole number of planner steps (the warm start
// shifts by whole steps) and of command periods.
inline ConfigError check(const LoopConfig& c, double planner_dt_s) {
  if (c.replan_period_us == 0 || c.command_period_us == 0) return ConfigError::zero_period;
  if (c.replan_period_us % c.command_period_us != 0) return ConfigError::command_not_divisor;
  const double steps = double(c.replan_period_us) * 1e-6 / planner_dt_s;
  const double whole = double(static_cast<long long>(steps + 0.5));
  if (whole < 1 || steps - whole > 1e-9 || whole - steps > 1e-9)
    return ConfigError::command_not_divisor;
  if (c.solve_budget_us == 0 || c.solve_budget_us + c.command_period_us > c.replan_period_us)
    return ConfigError::budget_too_long;
  if (c.max_fallback_cycles < 1 || c.max_iterations < 1 || !(c.safe_stop_decel_m_s2 > 0) ||
      !(c.safe_stop_jerk_m_s3 > 0) || c.max_state_age_us == 0 || !(c.max_steer_rate_rad_s > 0) ||
      !(c.max_jerk_m_s3 > 0) || !(c.conduct_tolerance > 0) || c.clearance_lookahead_us == 0 ||
      !(c.safe_stop_offset_m >= 0) || !(c.body_margin_m >= 0) ||
      !(c.bodies.car_rear_overhang_m >= 0) || !(c.bodies.car_length_m > 0) ||
      !(c.bodies.car_width_m > 0) || !(c.bodies.pedestrian_radius_m > 0))
    return ConfigError::bad_bound;
  return ConfigError::none;
}

constexpr const char* to_string(ConfigError e) {
  switch (e) {
    case ConfigError::none:
      return "none";
    case ConfigError::zero_period:
      return "a period is zero";
    case ConfigError::command_not_divisor:
      return "replan period is not a whole number of command periods and planner steps";
    case ConfigError::budget_too_long:
      return "solve budget leaves no command period in the cycle";
    case ConfigError::bad_bound:
      return "a bound is not positive";
    case ConfigError::stop_offset_outside_lane:
      return "the safe stop's offset is not inside the ego's lane bound";
  }
  return "?";
}

}  // namespace vigil::firmware
