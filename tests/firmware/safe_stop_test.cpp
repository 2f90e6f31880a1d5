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

// 1 m right of the centre line, heading along it: the lane keeper wants
// 0.15 rad/m x 1 m = 0.15 rad to the left (negative). The wheels lag at
// 0.5 rad right, but the command steers from the 0 rad it commands now:
// 4 /s x (-0.15 - 0) = -0.6 rad/s. From the measured 0.5 rad it would ask
// for -2.6, saturated at -1, around an angle the servo has not reached.
TEST(SafeStop, SteersFromTheAngleItCommandsNotTheMeasuredOne) {
  const double x[6] = {1.0, 0.0, 0.0, 3.0, 0.5, 0.0};
  const hal::Command c = safe_stop_command(northbound(), x, 0.0, 3.0, 2.0);
  EXPECT_EQ(c.steer_rad, 0.0);
  EXPECT_NEAR(c.steer_rate_rad_s, -0.6, 1e-12);
  EXPECT_TRUE(c.safe_stop);
  EXPECT_EQ(c.accel_m_s2, -3.0);
}

TEST(SafeStop, StoppedHoldsStill) {
  const double x[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const hal::Command c = safe_stop_command(northbound(), x, 0.0, 3.0, 2.0);
  EXPECT_EQ(c.accel_m_s2, 0.0);
  EXPECT_EQ(c.jerk_m_s3, 0.0);
  EXPECT_EQ(c.steer_rate_rad_s, 0.0);
}

}  // namespace
}  // namespace vigil::firmware
