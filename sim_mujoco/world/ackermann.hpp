#pragma once
// Ackermann steering: the bicycle model's single front wheel at angle phi
// (planner sign, positive turns right) becomes two knuckle angles whose
// wheel axles both point at the bicycle's turn centre, on the rear axle
// line at R = L / tan(phi) from its midpoint. With both knuckles at the
// same angle instead, the four tyres disagree about the turn centre and
// scrub: measured at 3 m/s with phi = 0.6 rad, that cost 7 % of yaw rate
// and 6 % of speed, and the contacts chattered (forward acceleration
// noise ~1.7 m/s^2 rms).
#include <cmath>

namespace vigil::sim {

// Left wheel at +half_track_m (body +y is left), right at -half_track_m.
inline void ackermann_knuckles_rad(double phi_rad, double wheelbase_m, double half_track_m,
                                   double& left_rad, double& right_rad) {
  const double L = wheelbase_m, t = std::tan(phi_rad);
  left_rad = std::atan(L * t / (L + half_track_m * t));   // outer in a right turn
  right_rad = std::atan(L * t / (L - half_track_m * t));  // inner in a right turn
}

// The bicycle angle two knuckle angles stand for: each knuckle's own
// inverse of the map above, averaged (in tan phi), so it is exact when the
// knuckles sit on their Ackermann targets and smooth through zero.
inline double bicycle_angle_rad(double left_rad, double right_rad, double wheelbase_m,
                                double half_track_m) {
  const double L = wheelbase_m, tl = std::tan(left_rad), tr = std::tan(right_rad);
  const double from_left = L * tl / (L - half_track_m * tl);
  const double from_right = L * tr / (L + half_track_m * tr);
  return std::atan(0.5 * (from_left + from_right));
}

// The largest bicycle angle whose inner knuckle stays within its hinge
// range knuckle_limit_rad.
inline double bicycle_limit_rad(double knuckle_limit_rad, double wheelbase_m, double half_track_m) {
  const double t = std::tan(knuckle_limit_rad);
  return std::atan(wheelbase_m * t / (wheelbase_m + half_track_m * t));
}

}  // namespace vigil::sim
