#pragma once
// The minimal-risk manoeuvre: hold the lane, brake to a stop at no more than
// decel_max with no more than jerk_max, then hold still.
#include "firmware/lane_keeping.hpp"
#include "hal/actuator.hpp"

namespace vigil::firmware {

template <typename Lane>
hal::Command safe_stop_command(const Lane& ego_lane, const double (&x)[6], double decel_max_m_s2,
                               double jerk_max_m_s3) {
  // x = (p_x, p_y, theta, v, phi, a)
  LaneKeepingGains g;
  g.max_jerk_m_s3 = jerk_max_m_s3;
  const LaneError e = lane_error(ego_lane, x[0], x[1], x[2]);
  const double v = x[3], phi = x[4], a = x[5];
  const CarCommand steer = keep_lane_car(e, v, phi, a, v, g);
  // Aim for -decel while moving; near standstill, bring a back to 0 so the
  // car stops instead of reversing.
  const double a_target = v > 0.3 ? -decel_max_m_s2 : (v > 0.0 ? -decel_max_m_s2 * v / 0.3 : 0.0);
  hal::Command c;
  c.steer_rate_rad_s = steer.steer_rate_rad_s;
  c.jerk_m_s3 = clampd(g.accel * (a_target - a), jerk_max_m_s3);
  c.steer_rad = phi;
  c.accel_m_s2 = a_target;
  c.safe_stop = true;
  return c;
}

}  // namespace vigil::firmware
