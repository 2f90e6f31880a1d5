#pragma once
// The minimal-risk manoeuvre: brake to a stop at no more than decel_max with
// no more than jerk_max, then hold still, steering meanwhile toward a line
// lateral_target_m from the lane's centre (positive: left of it).
#include <algorithm>
#include <cmath>

#include "hal/actuator.hpp"
#include "planner/control/lane_keeping.hpp"

namespace vigil::firmware {

// steer_rad and accel_m_s2 are the steering angle and acceleration this
// manoeuvre commands now: the last command's moved on by its rates (the
// caller keeps them; on the first tick the measured angle and the last
// plan command's acceleration). Steering toward
// the lane from the measured angle instead would re-anchor every command on
// a servo that lags it, and the wheels would barely move (the SIL car left
// its lane by 2.6 m that way). The command carries accel_m_s2, not the
// braking it aims for: a low-level controller that tracks the command's
// acceleration then brakes at the jerk limit, not in one step. x is the
// ego's state as last measured, or as dead_reckon() carries it on.
//
// accel_offset_m_s2 is what the car adds, unseen, to every commanded
// acceleration (estimate_accel_offset); the braking aims that much lower.
template <typename Lane>
hal::Command safe_stop_command(const Lane& ego_lane, const double (&x)[6], double steer_rad,
                               double accel_m_s2, double lateral_target_m, double decel_max_m_s2,
                               double jerk_max_m_s3, double accel_offset_m_s2 = 0.0) {
  // x = (p_x, p_y, theta, v, phi, a)
  planner::control::LaneKeepingGains g;
  g.max_jerk_m_s3 = jerk_max_m_s3;
  // Stiffer than the keeper's cruising gains, so the car reaches its line
  // in the few metres a stop takes; the heading gain keeps the damping
  // ratio of the lateral loop near 0.7 at any speed (1.8 / (2 sqrt(0.4 L))).
  g.lateral_rad_per_m = 0.4;
  g.heading = 1.8;
  // The braking aims at -v / kStopTimeConstant_s, within +-decel_max: the
  // full deceleration down to decel_max * kStopTimeConstant_s (0.75 m/s at
  // 3 m/s^2), then easing off with the speed, so the car comes to rest as
  // the acceleration reaches 0, and a car rolling back is pushed forward.
  // One law from the first tick to standstill: nothing to switch between,
  // so the jerk does not chatter at the release or at rest. With the
  // acceleration tracked at g.accel = 4 / kStopTimeConstant_s the speed
  // loop (s^2 + g.accel s + g.accel / kStopTimeConstant_s) is critically
  // damped: the car does not roll back past 0.
  constexpr double kStopTimeConstant_s = 0.25;
  g.accel = 4.0 / kStopTimeConstant_s;
  planner::control::LaneError e = planner::control::lane_error(ego_lane, x[0], x[1], x[2]);
  e.lateral_m -= lateral_target_m;
  const double v = x[3], a = accel_m_s2;
  const planner::control::CarCommand steer =
      planner::control::keep_lane_car(e, v, steer_rad, a, v, g);
  const double a_target =
      planner::control::clampd(-v / kStopTimeConstant_s - accel_offset_m_s2, decel_max_m_s2);
  const double jerk = planner::control::clampd(g.accel * (a_target - a), jerk_max_m_s3);
  hal::Command c;
  c.steer_rate_rad_s = steer.steer_rate_rad_s;
  c.jerk_m_s3 = jerk;
  c.steer_rad = steer_rad;
  c.accel_m_s2 = accel_m_s2;
  c.safe_stop = true;
  return c;
}

// Near rest, what the car adds unseen to the commanded acceleration (a
// slope, a brake that bites late, or the kinematic plant integrating jerk
// from a different acceleration than the one the loop last commanded).
// Against such an offset delta the braking law on the speed alone settles
// at v = delta * 0.25 s: vigil-firmware-host's stop rolled back at
// -0.09 m/s for good. The estimate moves at kOffsetRate_per_s toward the
// speed's measured change less the commanded one, so the speed's noise
// enters times the rate, not divided by the tick. Above kObserveBelow_m_s
// it is held: braking from speed is the law's own, and a lagging servo
// must not read as an offset there.
inline double estimate_accel_offset(double offset_m_s2, double v_m_s, double v_before_m_s,
                                    double commanded_accel_m_s2, double dt_s) {
  constexpr double kOffsetRate_per_s = 1.0, kObserveBelow_m_s = 0.3, kMaxOffset_m_s2 = 1.0;
  if (!(dt_s > 0.0) || std::fabs(v_m_s) > kObserveBelow_m_s) return offset_m_s2;
  const double seen = (v_m_s - v_before_m_s) - commanded_accel_m_s2 * dt_s;  // m/s over dt
  offset_m_s2 += kOffsetRate_per_s * (seen - offset_m_s2 * dt_s);
  return planner::control::clampd(offset_m_s2, kMaxOffset_m_s2);
}

// The ego's state dt_s on (the time since the last command), under the
// steering angle and acceleration then commanded (Euler on bicycle6): what
// the stop steers and brakes by while no measurement is trusted, so that it
// neither brakes forever on a frozen speed nor stops braking on a frozen
// one. The speed ends at 0: brakes stop a car, they do not reverse it.
inline void dead_reckon(double (&x)[6], double steer_rad, double accel_m_s2, double dt_s,
                        double wheelbase_m) {
  const double v = x[3];
  x[0] += v * std::sin(x[2]) * dt_s;
  x[1] += v * std::cos(x[2]) * dt_s;
  x[2] += v / wheelbase_m * std::tan(steer_rad) * dt_s;
  x[3] = std::max(0.0, v + accel_m_s2 * dt_s);
  x[4] = steer_rad;
  x[5] = accel_m_s2;
}

// Where the manoeuvre stops across its lane: offset_m from the centre line,
// on the side away from the other road user nearest the ego (whose position
// is (other_x_m, other_y_m)): a car standing at its lane's far edge leaves
// more room to one that drifts across. It moves across only while it still
// rolls: about 0.5 m in a stop from 3 m/s.
template <typename Lane>
double stop_lateral_target_m(const Lane& ego_lane, const double (&x)[6], double other_x_m,
                             double other_y_m, double offset_m) {
  const double ego = planner::control::lane_error(ego_lane, x[0], x[1], x[2]).lateral_m;
  const double other = planner::control::lane_error(ego_lane, other_x_m, other_y_m, x[2]).lateral_m;
  return other > ego ? -offset_m : offset_m;
}

}  // namespace vigil::firmware
