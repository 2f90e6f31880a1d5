// How the SIL's cars take their lane's bends (sim_mujoco/sil/lane_bends.hpp),
// without a world.
#include "sim_mujoco/sil/lane_bends.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/scenarios/intersection.hpp"
#include "sim_mujoco/sil/behaviours.hpp"

namespace vigil::sim {
namespace {

planner::Polyline<double> left_turn() {
  const auto spec = planner::scenario::intersection<double, 10>(0);
  return spec.lanes[1];
}

TEST(LaneBends, AStraightLaneHasNoBendAndNoSpeedCap) {
  planner::Polyline<double> lane;
  lane.points[0] = {0.0, -1000.0};
  lane.points[1] = {0.0, 1000.0};
  lane.count = 2;
  const LaneBends bends(lane);
  EXPECT_EQ(bends.curvature_1_m(1000.0), 0.0);
  EXPECT_EQ(bends.speed_cap_m_s(1000.0, 8.0), 8.0);
  EXPECT_NEAR(bends.arc_length_m(0.3, 5.0), 1005.0, 1e-9);
}

// The intersection's left turn: 90 degrees to the left (heading pi -> pi/2)
// between (-10, 18) and (-4, 12), about 10 m of lane.
TEST(LaneBends, TheLeftTurnIsTakenSlowlyAndSteeredLeft) {
  const LaneBends bends(left_turn());
  const double corner = bends.arc_length_m(-9.0, 14.0);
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

// A cooperative car entering the bend on its centre line steers left at
// more than the 0.3 rad the lane error alone may ask for, and slows.
TEST(LaneBends, ACooperativeCarSteersIntoTheBend) {
  const AgentController c(Behaviour::cooperative, left_turn(), 8.95, Lapse{}, nullptr);
  const AgentView self{-9.4, 14.8, 2.98, 6.0, 0.0, true};
  const AgentTargets t = c.targets(3.0, self, -2.0, -10.0);
  EXPECT_LT(t.steer_or_rate, -0.3);
  EXPECT_GE(t.steer_or_rate, -0.6);
  EXPECT_LT(t.speed_m_s, 6.0);
}

}  // namespace
}  // namespace vigil::sim
