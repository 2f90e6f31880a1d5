// The minimal-risk manoeuvre's command (firmware/safe_stop.hpp), by hand.
#include "firmware/safe_stop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
  const hal::Command c = safe_stop_command(northbound(), x, 0.0, 0.0, 0.0, 3.0, 2.0);
  EXPECT_EQ(c.steer_rad, 0.0);
  EXPECT_NEAR(c.steer_rate_rad_s, -0.4, 1e-12);
  EXPECT_TRUE(c.safe_stop);
}

// The command carries the acceleration the manoeuvre has reached, and its
// jerk moves it toward the braking it aims for: from 0 m/s^2 the first
// command says 0 and -2 m/s^3, not -3 m/s^2 at once. The measured
// acceleration (x[5], 1 m/s^2 here) does not re-anchor it.
TEST(SafeStop, BrakesAtTheJerkLimitFromTheAccelerationItCommands) {
  const double x[6] = {0.0, 0.0, 0.0, 3.0, 0.0, 1.0};
  const hal::Command c = safe_stop_command(northbound(), x, 0.0, 0.0, 0.0, 3.0, 2.0);
  EXPECT_EQ(c.accel_m_s2, 0.0);
  EXPECT_EQ(c.jerk_m_s3, -2.0);
  const hal::Command braking = safe_stop_command(northbound(), x, 0.0, -3.0, 0.0, 3.0, 2.0);
  EXPECT_EQ(braking.accel_m_s2, -3.0);
  EXPECT_EQ(braking.jerk_m_s3, 0.0);
}

TEST(SafeStop, StoppedHoldsStill) {
  const double x[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const hal::Command c = safe_stop_command(northbound(), x, 0.0, 0.0, 0.0, 3.0, 2.0);
  EXPECT_EQ(c.accel_m_s2, 0.0);
  EXPECT_EQ(c.jerk_m_s3, 0.0);
  EXPECT_EQ(c.steer_rate_rad_s, 0.0);
}

// The stop against a car that does what it is told (v' = a, a' = jerk, no
// clamp at 0, so a reversal would show), measured exactly each 10 ms tick.
// From 8 m/s: 0.3 s of ramp at 10 m/s^3 to -3 m/s^2, braking to 0.75 m/s,
// then easing off with the speed. At rest within 3.5 s, without rolling
// back, and the jerk changes sign a few times, not on every tick.
TEST(SafeStop, StopsAtRestWithoutReversingOrChattering) {
  double x[6] = {0.0, 0.0, 0.0, 8.0, 0.0, 0.0};
  double accel = 0.0, min_v = 8.0, min_accel = 0.0, last_jerk = 0.0;
  int sign_changes = 0;
  const double dt_s = 0.01;
  for (int k = 0; k < 600; ++k) {
    const hal::Command c = safe_stop_command(northbound(), x, 0.0, accel, 0.0, 3.0, 10.0);
    EXPECT_LE(std::fabs(c.jerk_m_s3), 10.0);
    if (c.jerk_m_s3 * last_jerk < 0 && std::fabs(c.jerk_m_s3) > 0.1) ++sign_changes;
    if (std::fabs(c.jerk_m_s3) > 0.1) last_jerk = c.jerk_m_s3;
    x[1] += x[3] * dt_s;
    x[3] += accel * dt_s;
    accel += c.jerk_m_s3 * dt_s;
    min_v = std::min(min_v, x[3]);
    min_accel = std::min(min_accel, accel);
    if (k == 350) {
      EXPECT_LT(std::fabs(x[3]), 1e-2) << "still moving after 3.5 s";
    }
  }
  EXPECT_GE(min_accel, -3.0 - 1e-9);
  EXPECT_LT(min_accel, -2.99) << "never braked at its limit";
  EXPECT_GT(min_v, -0.02) << "rolled back";
  EXPECT_LT(std::fabs(x[3]), 1e-4);
  EXPECT_LT(std::fabs(accel), 1e-3) << "stopped, still braking";
  EXPECT_LE(sign_changes, 3) << "the jerk chatters";
}

// A measured roll-back is pushed forward, not held at a = 0.
TEST(SafeStop, RollingBackIsPushedForward) {
  const double x[6] = {0.0, 0.0, 0.0, -0.5, 0.0, 0.0};
  EXPECT_GT(safe_stop_command(northbound(), x, 0.0, 0.0, 0.0, 3.0, 10.0).jerk_m_s3, 1.0);
}

TEST(SafeStop, DeadReckoningFollowsTheBicycle) {
  double x[6] = {0.0, 0.0, 0.0, 2.0, 0.0, 0.0};
  dead_reckon(x, 0.1, -1.0, 0.1, 4.0);
  EXPECT_DOUBLE_EQ(x[1], 0.2);
  EXPECT_DOUBLE_EQ(x[2], 2.0 / 4.0 * std::tan(0.1) * 0.1);
  EXPECT_DOUBLE_EQ(x[3], 1.9);
  EXPECT_EQ(x[4], 0.1);
  EXPECT_EQ(x[5], -1.0);
  x[3] = 0.05;
  dead_reckon(x, 0.1, -1.0, 0.1, 4.0);
  EXPECT_EQ(x[3], 0.0) << "brakes do not reverse a car";
}

// On the centre line, told to stop 0.25 m right of it: the keeper sees the
// car 0.25 m left of its line and steers right, 4 /s x 0.4 x 0.25 = 0.4 rad/s.
TEST(SafeStop, SteersTowardTheLineItIsGiven) {
  const double x[6] = {0.0, 0.0, 0.0, 3.0, 0.0, 0.0};
  EXPECT_NEAR(safe_stop_command(northbound(), x, 0.0, 0.0, -0.25, 3.0, 2.0).steer_rate_rad_s, 0.4,
              1e-12);
  EXPECT_NEAR(safe_stop_command(northbound(), x, 0.0, 0.0, 0.25, 3.0, 2.0).steer_rate_rad_s, -0.4,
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
