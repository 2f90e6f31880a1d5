#pragma once
// The planner measures heading theta from +y toward +x (clockwise seen
// from above); MuJoCo bodies carry yaw, the angle of their +x axis from
// world +x, counter-clockwise. Forward is (sin theta, cos theta) =
// (cos yaw, sin yaw), so theta = pi/2 - yaw.
#include <cmath>

namespace vigil::sim {

inline constexpr double kPi = 3.14159265358979323846;

inline double yaw_from_theta_rad(double theta_rad) { return kPi / 2 - theta_rad; }
inline double theta_from_yaw_rad(double yaw_rad) { return kPi / 2 - yaw_rad; }

// Angle folded into [-pi, pi).
inline double wrap_pi_rad(double angle_rad) {
  return angle_rad - 2 * kPi * std::floor((angle_rad + kPi) / (2 * kPi));
}

// Yaw of a unit quaternion (w, x, y, z): the heading of the rotated +x axis
// projected on the ground plane.
inline double yaw_of_quat_rad(const double q[4]) {
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
}

// The pure-yaw rotation as a quaternion (w, x, y, z).
inline void quat_of_yaw(double yaw_rad, double q[4]) {
  q[0] = std::cos(yaw_rad / 2);
  q[1] = 0;
  q[2] = 0;
  q[3] = std::sin(yaw_rad / 2);
}

}  // namespace vigil::sim
