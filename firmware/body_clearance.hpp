#pragma once
// Every plan, converged or not, must keep the ego's body clear of the other
// road users' bodies where they are predicted to be if they merely keep
// their lanes (planner/control/benign_prediction.hpp), for as long as the
// loop would take to stop. The game's own rows cannot promise that: a
// converged plan at T_adv 0 counts on the others steering away from the
// ego (their cooperative proximity terms), and at the intersection such
// plans drove the ego into a left turner that kept its lane (19 of 20 SIL
// runs once the re-solves converged more often; sim_mujoco/sil/
// EXPERIMENTS.md). Bodies, not reference points: two cars nose to nose
// touch with their rear axles 8.7 m apart, side by side at 1.8 m.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "firmware/loop_config.hpp"
#include "planner/core/static_for.hpp"

namespace vigil::firmware {

// Circles along a body's heading from its reference point (a car's rear
// axle, a pedestrian's centre) that cover its footprint.
struct Footprint {
  int count = 1;
  std::array<double, 3> along_m{};
  double radius_m = 0;
};

// The car's box, rear_overhang_m behind its rear axle to length_m further
// on and width_m wide, as three circles, each covering a third of it.
inline Footprint car_footprint(const BodyGeometry& g) {
  Footprint f;
  f.count = 3;
  const double third_m = g.car_length_m / 3;
  for (int c = 0; c < 3; ++c) f.along_m[c] = -g.car_rear_overhang_m + (c + 0.5) * third_m;
  f.radius_m = std::hypot(0.5 * third_m, 0.5 * g.car_width_m);
  return f;
}

inline Footprint pedestrian_footprint(const BodyGeometry& g) {
  Footprint f;
  f.radius_m = g.pedestrian_radius_m;
  return f;
}

// The least distance between the two footprints' edges (m; < 0: overlap).
// Positions at offsets o and o + 1 of the state, heading at o + 2, both
// models' convention: forward is (sin theta, cos theta).
template <typename StateA, typename StateB>
double footprint_gap_m(const StateA& a, int oa, const Footprint& fa, const StateB& b, int ob,
                       const Footprint& fb) {
  const double sa = std::sin(double(a(oa + 2))), ca = std::cos(double(a(oa + 2)));
  const double sb = std::sin(double(b(ob + 2))), cb = std::cos(double(b(ob + 2)));
  double nearest_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < fa.count; ++i)
    for (int j = 0; j < fb.count; ++j) {
      const double dx = double(a(oa)) + fa.along_m[i] * sa - double(b(ob)) - fb.along_m[j] * sb;
      const double dy =
          double(a(oa + 1)) + fa.along_m[i] * ca - double(b(ob + 1)) - fb.along_m[j] * cb;
      nearest_m = std::min(nearest_m, std::sqrt(dx * dx + dy * dy));
    }
  return nearest_m - fa.radius_m - fb.radius_m;
}

// How long the loop may take to stop from speed_m_s: the cycles it may run
// on without a usable plan, the next one's SAFE_STOP, then the jerk-limited
// ramp to full braking and the braking itself (s).
inline double stopping_horizon_s(const LoopConfig& c, double speed_m_s) {
  return double(c.max_fallback_cycles + 1) * double(c.replan_period_us) * 1e-6 +
         std::max(0.0, speed_m_s) / c.safe_stop_decel_m_s2 +
         c.safe_stop_decel_m_s2 / c.safe_stop_jerk_m_s3;
}

// Over steps 1..steps the ego's planned footprint keeps margin_m from every
// other's predicted one, or, where they are closer than that at step 0,
// does not come closer. plan.x[0] and prediction.x[0] are the measured x_0.
template <typename P, typename Traj>
bool bodies_stay_apart(const Traj& plan, const Traj& prediction, int steps, const BodyGeometry& g,
                       double margin_m) {
  steps = std::min(steps, P::K);
  const auto footprint = [&](int i) {
    return P::has_steering[i] ? car_footprint(g) : pedestrian_footprint(g);
  };
  const Footprint ego = footprint(0);
  bool apart = true;
  planner::static_for<P::N>([&](auto J) {
    constexpr int j = J, o = P::state_offset[j];
    if (j == 0 || !apart) return;
    const Footprint other = footprint(j);
    const double required_m =
        std::min(margin_m, footprint_gap_m(plan.x[0], 0, ego, prediction.x[0], o, other));
    for (int k = 1; k <= steps && apart; ++k)
      apart = footprint_gap_m(plan.x[k], 0, ego, prediction.x[k], o, other) >= required_m;
  });
  return apart;
}

}  // namespace vigil::firmware
