// How a driver takes its lane's bends (planner/control/lane_bends.hpp), and
// the benign prediction that drives so (benign_prediction.hpp).
#include "planner/control/lane_bends.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/control/benign_prediction.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::planner::control {
namespace {

Polyline<double> left_turn() {
  const auto spec = scenario::intersection<double, 10>(0);
  return spec.lanes[1];
}

TEST(LaneBends, AStraightLaneHasNoBendAndNoSpeedCap) {
  Polyline<double> lane;
  lane.points[0] = {0.0, -1000.0};
  lane.points[1] = {0.0, 1000.0};
  lane.count = 2;
  const LaneBends bends(lane);
  EXPECT_EQ(bends.curvature_1_m(1000.0), 0.0);
  EXPECT_EQ(bends.speed_cap_m_s(1000.0, 8.0), 8.0);
  EXPECT_NEAR(arc_length_m(lane, 0.3, 5.0), 1005.0, 1e-9);
}

// The intersection's left turn: 90 degrees to the left (heading pi -> pi/2)
// between (-10, 18) and (-4, 12), about 10 m of lane.
TEST(LaneBends, TheLeftTurnIsTakenSlowlyAndSteeredLeft) {
  const Polyline<double> lane = left_turn();
  const LaneBends bends(lane);
  const double corner = arc_length_m(lane, -9.0, 14.0);
  EXPECT_LT(bends.curvature_1_m(corner), -0.1);  // left, radius under 10 m
  double total_turn = 0;
  for (double s = corner - 30; s < corner + 30; s += 0.01)
    total_turn += 0.01 * bends.curvature_1_m(s);
  EXPECT_NEAR(total_turn, -3.141592653589793 / 2, 0.02);
  // In the bend, at most sqrt(a_lat R); 40 m before it, v_ref again.
  const double in_bend = bends.speed_cap_m_s(corner, 8.95);
  EXPECT_LT(in_bend, 5.0);
  EXPECT_NEAR(in_bend, std::sqrt(kLateralAccelM_S2 / std::fabs(bends.curvature_1_m(corner))), 0.5);
  EXPECT_EQ(bends.speed_cap_m_s(corner - 40, 8.95), 8.95);
  // Braking toward it at kBrakeM_S2: the cap falls as the bend nears.
  EXPECT_LT(bends.speed_cap_m_s(corner - 10, 8.95), bends.speed_cap_m_s(corner - 15, 8.95));
  // Past it, none.
  EXPECT_EQ(bends.speed_cap_m_s(corner + 20, 8.95), 8.95);
}

// Largest distance (m) of player I's predicted position from its lane.
template <int I, typename Spec, typename Traj>
double worst_lane_distance_m(const Spec& spec, const Traj& traj, int steps) {
  constexpr int o = Spec::P::state_offset[I];
  double worst = 0;
  for (int k = 0; k <= steps; ++k) {
    const Eigen::Vector2d p(traj.x[k](o), traj.x[k](o + 1));
    worst = std::max(worst, nearest_point(spec.lanes[I], p).distance_m);
  }
  return worst;
}

// The firmware judges plans against this prediction, and the intersection's
// cold solve starts from it. Keeping its 8.1 m/s through the bend, the left
// turner ran 5.6 m from its lane, across the ego's; slowing for it (to
// about 4.4 m/s), it stays within its lane's 2.5 m (2.26 m at worst, where
// the lane keeper's 0.5 rad of steering runs out).
TEST(BenignPrediction, TheLeftTurnerStaysInItsLaneThroughTheBend) {
  using Spec = scenario::IntersectionSpec<double, 80>;
  static const Spec spec = scenario::intersection<double, 80>(0);
  static Trajectory<Spec::P> traj;
  predict_benign(spec, 80, 0.0, traj);
  EXPECT_LT(worst_lane_distance_m<1>(spec, traj, 80), spec.lanes[1].half_width_m);
  const double v_min = [&] {
    double v = 1e9;
    for (int k = 0; k <= 80; ++k) v = std::min(v, traj.x[k](6 + 3));
    return v;
  }();
  EXPECT_LT(v_min, 5.0);              // it slowed for the bend
  EXPECT_GT(traj.x[80](6 + 0), 0.0);  // and went round it, east along y = 12
}

// On straight lanes the bends change nothing: the oncoming car's prediction
// is the plain lane keeper's, bit for bit.
TEST(BenignPrediction, StraightLanesAreThePlainLaneKeeper) {
  using Spec = scenario::OncomingSpec<double, 50>;
  static const Spec spec = scenario::oncoming<double, 50>(0);
  static Trajectory<Spec::P> traj;
  predict_benign(spec, 50, 0.0, traj);
  Spec::P::State x = spec.x0;
  for (int k = 0; k < 50; ++k) {
    const auto xi = x.segment<6>(6);
    const LaneError e = lane_error(spec.lanes[1], xi(0), xi(1), xi(2));
    const CarCommand c = keep_lane_car(e, xi(3), xi(4), xi(5), spec.x0(9), LaneKeepingGains{});
    EXPECT_EQ(traj.u[k](2), c.steer_rate_rad_s) << "step " << k;
    EXPECT_EQ(traj.u[k](3), c.jerk_m_s3) << "step " << k;
    x = traj.x[k + 1];
  }
}

}  // namespace
}  // namespace vigil::planner::control
