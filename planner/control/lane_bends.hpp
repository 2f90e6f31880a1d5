#pragma once
// How a driver takes the bends of its lane: slower than v_ref where the lane
// turns (tyres and comfort allow kLateralAccelM_S2), braking for a bend
// ahead at kBrakeM_S2, and steering into the bend (the turn's curvature as
// a feed-forward) instead of waiting for the lane error to build up.
// Without it a car keeps v_ref through the intersection's left turn (a
// 90 degree bend over ~10 m), cannot make it, and crosses the ego's lane
// 6 m beyond its own. On a straight lane neither term does anything. The
// SIL's simulated drivers and the firmware's benign prediction both drive
// so.
#include <algorithm>
#include <cmath>

#include "planner/control/lane_keeping.hpp"
#include "planner/costs/polyline.hpp"

namespace vigil::planner::control {

inline constexpr double kLateralAccelM_S2 = 3.0;
inline constexpr double kBrakeM_S2 = 2.0;
// A polyline turns at its vertices; each turn is spread over this much arc
// length (m) around its vertex, which is how a driver rounds a corner.
inline constexpr double kBendSpreadM = 10.0;

// Arc length (m) along the lane of its point nearest to (px, py).
template <typename Scalar, int MaxPoints>
double arc_length_m(const Polyline<Scalar, MaxPoints>& lane, double px, double py) {
  double best_d2 = 1e300, best_s = 0, s0 = 0;
  for (int k = 0; k + 1 < lane.count; ++k) {
    const double ax = double(lane.points[k](0)), ay = double(lane.points[k](1));
    const double ex = double(lane.points[k + 1](0)) - ax, ey = double(lane.points[k + 1](1)) - ay;
    const double len2 = ex * ex + ey * ey;
    const double t = std::clamp(((px - ax) * ex + (py - ay) * ey) / len2, 0.0, 1.0);
    const double qx = ax + t * ex - px, qy = ay + t * ey - py, d2 = qx * qx + qy * qy;
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = s0 + t * std::sqrt(len2);
    }
    s0 += std::sqrt(len2);
  }
  return best_s;
}

// A lane's bends, read off its vertices once; positions along the lane come
// from arc_length_m of that lane.
template <typename Scalar, int MaxPoints>
class LaneBends {
 public:
  LaneBends() = default;  // a lane without bends
  explicit LaneBends(const Polyline<Scalar, MaxPoints>& lane) : count_(lane.count) {
    double s = 0, heading_before = 0;
    for (int k = 0; k + 1 < lane.count; ++k) {
      const double dx = double(lane.points[k + 1](0)) - double(lane.points[k](0));
      const double dy = double(lane.points[k + 1](1)) - double(lane.points[k](1));
      const double heading = std::atan2(dx, dy);  // from +y
      vertex_s_m_[k] = s;
      turn_rad_[k] = k == 0 ? 0.0 : wrap_pi(heading - heading_before);
      heading_before = heading;
      s += std::sqrt(dx * dx + dy * dy);
    }
    for (int k = 1; k + 1 < lane.count; ++k) vertex_kappa_1_m_[k] = curvature_1_m(vertex_s_m_[k]);
  }

  // Curvature at arc length s (1/m; positive turns right, as heading from +y grows).
  double curvature_1_m(double s_m) const {
    double turn = 0;
    for (int k = 1; k + 1 < count_; ++k)
      if (std::fabs(s_m - vertex_s_m_[k]) <= 0.5 * kBendSpreadM) turn += turn_rad_[k];
    return turn / kBendSpreadM;
  }

  // The fastest speed from which a car at s can take every bend ahead.
  double speed_cap_m_s(double s_m, double v_ref_m_s) const {
    double cap = v_ref_m_s;
    for (int k = 1; k + 1 < count_; ++k) {
      const double end = vertex_s_m_[k] + 0.5 * kBendSpreadM;
      const double kappa = std::fabs(vertex_kappa_1_m_[k]);
      if (s_m > end || kappa <= 0) continue;  // behind, or no bend
      const double v_turn = std::sqrt(kLateralAccelM_S2 / kappa);
      const double to_bend = std::max(0.0, vertex_s_m_[k] - 0.5 * kBendSpreadM - s_m);
      cap = std::min(cap, std::sqrt(v_turn * v_turn + 2 * kBrakeM_S2 * to_bend));
    }
    return cap;
  }

 private:
  int count_ = 0;
  double vertex_s_m_[MaxPoints] = {};
  double turn_rad_[MaxPoints] = {};          // heading change at each vertex
  double vertex_kappa_1_m_[MaxPoints] = {};  // curvature there
};

}  // namespace vigil::planner::control
