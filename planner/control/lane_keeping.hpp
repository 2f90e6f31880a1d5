#pragma once
// A plain lane-and-speed tracker in the planner's conventions (heading from
// +y, positive steering turns right). Not part of the game: it drives the
// simulated agents that are not the ego (firmware's plant, SIL behaviours)
// and the ego's minimal-risk manoeuvre, all of which must agree on the
// conventions the game uses.
#include <algorithm>
#include <cmath>

#include "planner/costs/polyline.hpp"

namespace vigil::planner::control {

struct LaneKeepingGains {
  double lateral_rad_per_m = 0.15;  // desired steer (or yaw rate) per m of offset
  double heading = 1.2;             // per rad of heading error
  double steer_rate = 4.0;          // 1/s toward the desired steer
  double speed = 0.8;               // 1/s: desired acceleration per m/s of speed error
  double accel = 3.0;               // 1/s: jerk per m/s^2 of acceleration error
  double max_steer_rad = 0.5;
  double max_steer_rate_rad_s = 1.0;
  double max_accel_m_s2 = 3.0;
  double max_jerk_m_s3 = 5.0;
};

struct LaneError {
  double lateral_m;    // positive: left of the centre line
  double heading_rad;  // positive: pointing right of the lane direction
};

inline double wrap_pi(double a) {
  const double two_pi = 6.283185307179586;
  a = std::fmod(a + 3.141592653589793, two_pi);
  if (a < 0) a += two_pi;
  return a - 3.141592653589793;
}

template <typename Scalar, int MaxPoints>
LaneError lane_error(const Polyline<Scalar, MaxPoints>& lane, double px, double py, double theta) {
  const auto np = nearest_point(lane, Eigen::Matrix<Scalar, 2, 1>(Scalar(px), Scalar(py)));
  const double nx = double(np.normal(0)), ny = double(np.normal(1));
  const double lateral = nx * (px - double(np.q(0))) + ny * (py - double(np.q(1)));
  const double lane_heading = std::atan2(ny, -nx);  // tangent (n_y, -n_x), heading from +y
  return {lateral, wrap_pi(theta - lane_heading)};
}

inline double clampd(double v, double lim) { return std::max(-lim, std::min(lim, v)); }

// Bicycle6 (omega, j) toward the lane centre at speed v_ref, or braking at
// most `decel` when v_ref is 0 (the jerk bound keeps it comfortable).
// phi_ff_rad: the steering angle the lane's own bend asks for (lane_bends.hpp).
struct CarCommand {
  double steer_rate_rad_s, jerk_m_s3;
};

inline CarCommand keep_lane_car(const LaneError& e, double v, double phi, double a, double v_ref,
                                const LaneKeepingGains& g, double phi_ff_rad = 0) {
  const double phi_des = clampd(
      phi_ff_rad + g.lateral_rad_per_m * e.lateral_m - g.heading * e.heading_rad, g.max_steer_rad);
  const double a_des = clampd(g.speed * (v_ref - v), g.max_accel_m_s2);
  return {clampd(g.steer_rate * (phi_des - phi), g.max_steer_rate_rad_s),
          clampd(g.accel * (a_des - a), g.max_jerk_m_s3)};
}

// Unicycle4 (omega, a).
inline CarCommand keep_lane_walker(const LaneError& e, double v, double v_ref,
                                   const LaneKeepingGains& g) {
  return {
      clampd(g.lateral_rad_per_m * e.lateral_m - g.heading * e.heading_rad, g.max_steer_rate_rad_s),
      clampd(g.speed * (v_ref - v), g.max_accel_m_s2)};
}

}  // namespace vigil::planner::control
