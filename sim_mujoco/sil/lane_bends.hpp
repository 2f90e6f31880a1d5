#pragma once
// How a simulated driver takes the bends of its lane: slower than v_ref where
// the lane turns (its tyres and comfort allow kLateralAccelM_S2), braking
// for a bend ahead at kBrakeM_S2, and steering into the bend (the turn's
// curvature as a feed-forward) instead of waiting for the lane error to
// build up. Without this a car keeps v_ref through the intersection's
// left turn (a 90 degree bend over ~10 m), cannot make it, and crosses the
// ego's lane 6 m beyond its own: an agent the game assumes within 2.5 m of
// its lane was not. On a straight lane neither term does anything.
#include "planner/costs/polyline.hpp"

namespace vigil::sim {

inline constexpr double kLateralAccelM_S2 = 3.0;
inline constexpr double kBrakeM_S2 = 2.0;
// A polyline turns at its vertices; each turn is spread over this much arc
// length (m) around its vertex, which is how a driver rounds a corner.
inline constexpr double kBendSpreadM = 10.0;

class LaneBends {
 public:
  explicit LaneBends(const planner::Polyline<double>& lane);
  // Arc length (m) of the lane point nearest to (x, y).
  double arc_length_m(double x_m, double y_m) const;
  // Curvature at arc length s (1/m; positive turns right, as heading from +y grows).
  double curvature_1_m(double s_m) const;
  // The fastest speed from which a car at s can take every bend ahead.
  double speed_cap_m_s(double s_m, double v_ref_m_s) const;

 private:
  planner::Polyline<double> lane_;
  double vertex_s_m_[planner::Polyline<double>::kMaxPoints] = {};
  double turn_rad_[planner::Polyline<double>::kMaxPoints] = {};  // heading change at each vertex
  double vertex_kappa_1_m_[planner::Polyline<double>::kMaxPoints] = {};  // curvature there
};

}  // namespace vigil::sim
