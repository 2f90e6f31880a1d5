// The minimal-risk manoeuvre's command (firmware/safe_stop.hpp), by hand.
#include "firmware/safe_stop.hpp"

#include <gtest/gtest.h>

#include "planner/costs/polyline.hpp"

namespace vigil::firmware {
namespace {

planner::Polyline<double> northbound() {
  planner::Polyline<double> lane;
  lane.points[0] = {0.0, -1000.0};
  lane.points[1] = {0.0, 1000.0};
  lane.count = 2;
  return lane;
}

// 0.25 m right of the centre line, heading along it: the stop's keeper
// wants 0.4 rad/m x 0.25 m = 0.1 rad to the left (negative). The wheels lag
// at 0.5 rad right, but the command steers from the 0 rad it commands now:
// 4 /s x (-0.1 - 0) = -0.4 rad/s. From the measured 0.5 rad it would ask
// for -2.4, saturated at -1, around an angle the servo has not reached.
TEST(SafeStop, SteersFromTheAngleItCommandsNotTheMeasuredOne) {
  const double x[6] = {0.25, 0.0, 0.0, 3.0, 0.5, 0.0};
  const hal::Command c = safe_stop_command(northbound(), x, 0.0, 0.0, 3.0, 2.0);
  EXPECT_EQ(c.steer_rad, 0.0);
  EXPECT_NEAR(c.steer_rate_rad_s, -0.4, 1e-12);
  EXPECT_TRUE(c.safe_stop);
  EXPECT_EQ(c.accel_m_s2, -3.0);
}

TEST(SafeStop, StoppedHoldsStill) {
  const double x[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const hal::Command c = safe_stop_command(northbound(), x, 0.0, 0.0, 3.0, 2.0);
  EXPECT_EQ(c.accel_m_s2, 0.0);
  EXPECT_EQ(c.jerk_m_s3, 0.0);
  EXPECT_EQ(c.steer_rate_rad_s, 0.0);
}

// On the centre line, told to stop 0.25 m right of it: the keeper sees the
// car 0.25 m left of its line and steers right, 4 /s x 0.4 x 0.25 = 0.4 rad/s.
TEST(SafeStop, SteersTowardTheLineItIsGiven) {
  const double x[6] = {0.0, 0.0, 0.0, 3.0, 0.0, 0.0};
  EXPECT_NEAR(safe_stop_command(northbound(), x, 0.0, -0.25, 3.0, 2.0).steer_rate_rad_s, 0.4,
              1e-12);
  EXPECT_NEAR(safe_stop_command(northbound(), x, 0.0, 0.25, 3.0, 2.0).steer_rate_rad_s, -0.4,
              1e-12);
}

// Heading north, the oncoming lane is to the left (x < 0): stop to the right.
TEST(SafeStop, StopsOnTheSideAwayFromTheNearestRoadUser) {
  const double x[6] = {0.2, 0.0, 0.0, 3.0, 0.0, 0.0};
  EXPECT_EQ(stop_lateral_target_m(northbound(), x, -3.0, 20.0, 1.5), -1.5);
  EXPECT_EQ(stop_lateral_target_m(northbound(), x, 0.5, -10.0, 1.5), 1.5);
  // Sides are taken from the ego, not the centre line: a road user on the
  // line but left of an ego right of it is on the left.
  EXPECT_EQ(stop_lateral_target_m(northbound(), x, 0.0, 20.0, 1.5), -1.5);
}

}  // namespace
}  // namespace vigil::firmware
