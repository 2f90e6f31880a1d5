#include "sim_mujoco/sil/lane_bends.hpp"

#include <algorithm>
#include <cmath>

#include "planner/control/lane_keeping.hpp"
#include "sim_mujoco/sil/sil_metrics.hpp"

namespace vigil::sim {

LaneBends::LaneBends(const planner::Polyline<double>& lane) : lane_(lane) {
  double s = 0, heading_before = 0;
  for (int k = 0; k + 1 < lane.count; ++k) {
    const Eigen::Vector2d d = lane.points[k + 1] - lane.points[k];
    const double heading = std::atan2(d(0), d(1));  // from +y
    vertex_s_m_[k] = s;
    turn_rad_[k] = k == 0 ? 0.0 : planner::control::wrap_pi(heading - heading_before);
    heading_before = heading;
    s += d.norm();
  }
  for (int k = 1; k + 1 < lane.count; ++k) vertex_kappa_1_m_[k] = curvature_1_m(vertex_s_m_[k]);
}

double LaneBends::arc_length_m(double x_m, double y_m) const {
  return sim::arc_length_m(lane_, x_m, y_m);
}

double LaneBends::curvature_1_m(double s_m) const {
  double turn = 0;
  for (int k = 1; k + 1 < lane_.count; ++k)
    if (std::fabs(s_m - vertex_s_m_[k]) <= 0.5 * kBendSpreadM) turn += turn_rad_[k];
  return turn / kBendSpreadM;
}

double LaneBends::speed_cap_m_s(double s_m, double v_ref_m_s) const {
  double cap = v_ref_m_s;
  for (int k = 1; k + 1 < lane_.count; ++k) {
    const double end = vertex_s_m_[k] + 0.5 * kBendSpreadM;
    const double kappa = std::fabs(vertex_kappa_1_m_[k]);
    if (s_m > end || kappa <= 0) continue;  // behind, or no bend
    const double v_turn = std::sqrt(kLateralAccelM_S2 / kappa);
    const double to_bend = std::max(0.0, vertex_s_m_[k] - 0.5 * kBendSpreadM - s_m);
    cap = std::min(cap, std::sqrt(v_turn * v_turn + 2 * kBrakeM_S2 * to_bend));
  }
  return cap;
}

}  // namespace vigil::sim
