#include "sim_mujoco/sil/sil_metrics.hpp"

#include <algorithm>

#include "planner/control/lane_bends.hpp"

namespace vigil::sim {
namespace {

struct Box {
  double cx, cy, fx, fy, hl, hw;  // centre, forward unit vector, half sizes
};

Box make_box(const double s[3], const Footprint& f) {
  const double fx = std::sin(s[2]), fy = std::cos(s[2]);
  return {s[0] + f.centre_ahead_m * fx,
          s[1] + f.centre_ahead_m * fy,
          fx,
          fy,
          0.5 * f.length_m,
          0.5 * f.width_m};
}

// Half-extent of a box projected on axis (ax, ay).
double extent(const Box& b, double ax, double ay) {
  const double along = std::fabs(b.fx * ax + b.fy * ay), across = std::fabs(-b.fy * ax + b.fx * ay);
  return b.hl * along + b.hw * across;
}

}  // namespace

bool boxes_overlap(const double a[3], const double b[3], const Footprint& f) {
  const Box A = make_box(a, f), B = make_box(b, f);
  const double axes[4][2] = {{A.fx, A.fy}, {-A.fy, A.fx}, {B.fx, B.fy}, {-B.fy, B.fx}};
  const double dx = B.cx - A.cx, dy = B.cy - A.cy;
  for (const auto& ax : axes)
    if (std::fabs(dx * ax[0] + dy * ax[1]) > extent(A, ax[0], ax[1]) + extent(B, ax[0], ax[1]))
      return false;
  return true;
}

double point_to_box_m(const double car[3], double px, double py, const Footprint& f) {
  const Box b = make_box(car, f);
  const double dx = px - b.cx, dy = py - b.cy;
  const double along = std::fabs(dx * b.fx + dy * b.fy) - b.hl;
  const double across = std::fabs(-dx * b.fy + dy * b.fx) - b.hw;
  const double ox = std::max(along, 0.0), oy = std::max(across, 0.0);
  return std::sqrt(ox * ox + oy * oy);
}

double progress_m(const planner::Polyline<double>& lane, const double start[2],
                  const double end[2]) {
  return planner::control::arc_length_m(lane, end[0], end[1]) -
         planner::control::arc_length_m(lane, start[0], start[1]);
}

double lateral_accel_m_s2(double speed_m_s, double steer_rad, double wheelbase_m) {
  return speed_m_s * speed_m_s * std::tan(steer_rad) / wheelbase_m;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t i = std::size_t(std::lround(p * double(values.size() - 1)));
  return values[std::min(i, values.size() - 1)];
}

void record_ego_step(RunMetrics& m, const EgoStep& s) {
  const double lateral = std::fabs(s.lateral_m);
  m.max_lateral_offset_m = std::max(m.max_lateral_offset_m, lateral);
  const bool out = lateral > s.lane_half_width_m;
  if (out && !m.out_of_lane) ++m.lane_departures;
  m.out_of_lane = out;
  m.peak_lateral_accel_m_s2 =
      std::max(m.peak_lateral_accel_m_s2,
               std::fabs(lateral_accel_m_s2(s.speed_m_s, s.steer_rad, s.wheelbase_m)));
  m.peak_jerk_m_s3 = std::max(m.peak_jerk_m_s3, std::fabs(s.jerk_m_s3));
}

}  // namespace vigil::sim
