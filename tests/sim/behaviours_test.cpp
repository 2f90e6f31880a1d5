// The SIL agents' controllers on their own, without a world.
#include "sim_mujoco/sil/behaviours.hpp"

#include <gtest/gtest.h>

namespace vigil::sim {
namespace {

// A car driving north along x = 0 at 8 m/s, the ego somewhere on its road.
double yielding_speed(double ego_y) {
  planner::Polyline<double> lane;
  lane.points[0] = {0.0, -1000.0};
  lane.points[1] = {0.0, 1000.0};
  lane.count = 2;
  const AgentController c(Behaviour::yielding, lane, 8.0, Lapse{}, nullptr);
  const AgentView self{0.0, 0.0, 0.0, 8.0, 0.0, true};
  return c.targets(1.0, self, 0.0, ego_y).speed_m_s;
}

TEST(Behaviours, YieldingSlowsForTheEgoAheadAndStopsShortOfIt) {
  EXPECT_DOUBLE_EQ(yielding_speed(40.0), 8.0);  // far ahead
  EXPECT_DOUBLE_EQ(yielding_speed(kYieldFromM), 8.0);
  EXPECT_NEAR(yielding_speed(21.0), 8.0 * (21.0 - kYieldStopM) / (kYieldFromM - kYieldStopM),
              1e-12);
  EXPECT_DOUBLE_EQ(yielding_speed(kYieldStopM), 0.0);
  EXPECT_DOUBLE_EQ(yielding_speed(5.0), 0.0);
  EXPECT_DOUBLE_EQ(yielding_speed(-5.0), 8.0);  // behind it: nothing to give way to
}

TEST(Behaviours, YieldingIsAName) {
  Behaviour b;
  ASSERT_TRUE(parse_behaviour("yielding", b));
  EXPECT_EQ(b, Behaviour::yielding);
  EXPECT_STREQ(to_string(b), "yielding");
}

}  // namespace
}  // namespace vigil::sim
