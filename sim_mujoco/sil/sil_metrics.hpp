#pragma once
// What a SIL run is judged by, sampled at every physics step: contact
// (MuJoCo contacts between two cars, or their footprints overlapping),
// separation, lane departures, comfort.
#include <cmath>
#include <vector>

#include "planner/costs/polyline.hpp"

namespace vigil::sim {

struct Footprint {
  double length_m = 4.6, width_m = 1.8;  // cars; pedestrians are a 0.3 m disc
  // A state's position is the rear-axle midpoint (the bicycle model's, and
  // the MuJoCo chassis frame); the body box is centred this far ahead of it.
  double centre_ahead_m = 2.0;
};

// Oriented rectangles by separating axes; s = (p_x, p_y, heading from +y).
bool boxes_overlap(const double a[3], const double b[3], const Footprint& f);
// Distance from a point to a car's rectangle (0 inside).
double point_to_box_m(const double car[3], double px, double py, const Footprint& f);
// How far along the lane (arc length, m) from the start position to the end
// position; negative when the end is behind the start.
double progress_m(const planner::Polyline<double>& lane, const double start[2],
                  const double end[2]);
// A bicycle's lateral acceleration, v^2 tan(phi) / L (m/s^2).
double lateral_accel_m_s2(double speed_m_s, double steer_rad, double wheelbase_m);
// The element at rank round(p (n - 1)) of the sorted values (p in [0, 1]:
// 0 the least, 1 the greatest); 0 for no values.
double percentile(std::vector<double> values, double p);

// At or below this the ego counts as standing (m/s): a SAFE_STOP that has
// stopped creeps at a few cm/s while the controller holds it.
inline constexpr double kStandingM_S = 0.2;

struct RunMetrics {
  bool collision = false;
  double collision_time_s = -1;
  // |v| of the ego at the step before the first contact (0 without one):
  // whether the ego drove into the other or stood while the other drove into it.
  double ego_speed_at_collision_m_s = 0;
  // Between reference points (a car's rear axle, as the planner's proximity rows),
  // ego to the nearest agent: head-on, the bodies touch at about 8.6 m.
  double min_separation_m = 1e30;
  double min_separation_time_s = 0;
  int lane_departures = 0;  // entries of the ego's rear axle beyond its lane row's bound (d_lane)
  bool out_of_lane = false;
  double max_lateral_offset_m = 0;
  double peak_lateral_accel_m_s2 = 0;
  double peak_jerk_m_s3 = 0;  // of the ego's commands
};

// The ego at one physics step, as the metrics judge it.
struct EgoStep {
  double lateral_m;  // signed offset from its lane's centre line
  double lane_half_width_m;
  double speed_m_s, steer_rad, wheelbase_m;
  double jerk_m_s3;  // the command being applied
};
// Lane departures, the largest lateral offset, peak lateral acceleration
// and jerk, updated with one step.
void record_ego_step(RunMetrics& m, const EgoStep& s);

}  // namespace vigil::sim
