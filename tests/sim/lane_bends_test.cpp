// How the SIL's cars take their lane's bends (planner/control/lane_bends.hpp
// has the bend model and its tests), without a world.
#include <gtest/gtest.h>

#include "planner/scenarios/intersection.hpp"
#include "sim_mujoco/sil/behaviours.hpp"

namespace vigil::sim {
namespace {

planner::Polyline<double> left_turn() {
  const auto spec = planner::scenario::intersection<double, 10>(0);
  return spec.lanes[1];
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
