// Pedestrians move kinematically along the unicycle4 model (math.md §2) and
// their mocap body follows.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_rig.hpp"

namespace vigil::test {
namespace {

std::unique_ptr<sim::World> one_pedestrian(double theta_rad, double v_m_s) {
  sim::WorldSpec spec;
  spec.pedestrians = {{"ped", {3, -2, theta_rad, v_m_s}}};
  std::string error;
  auto w = sim::World::build(spec, VIGIL_SIM_MODELS_DIR, error);
  EXPECT_TRUE(w) << error;
  return w;
}

// Uncommanded, a pedestrian keeps walking at v0 along theta0 (east here).
TEST(PedestrianWalksUnicycle, KeepsItsInitialSpeedAndHeading) {
  auto w = one_pedestrian(kPi / 2, 1.4);
  ASSERT_TRUE(w);
  run_for(*w, 2);
  double x[4];
  w->pedestrian_state(0, x);
  EXPECT_NEAR(x[0], 3 + 2.8, 1e-9);
  EXPECT_NEAR(x[1], -2, 1e-9);
  EXPECT_DOUBLE_EQ(x[2], kPi / 2);
  EXPECT_EQ(x[3], 1.4);
}

// Heading rate omega at speed v is a circle of radius v / omega; the
// semi-implicit Euler steps of 2 ms stay within 2 mm of it over 5 s.
TEST(PedestrianWalksUnicycle, FollowsTheUnicycleCircleAndTheBodyFollows) {
  constexpr double kRate_rad_s = 0.3, kSpeed_m_s = 1.5, kTime_s = 5;
  auto w = one_pedestrian(0, 0);
  ASSERT_TRUE(w);
  w->set_pedestrian_command(0, kRate_rad_s, kSpeed_m_s);
  run_for(*w, kTime_s);
  // From (3, -2) heading north, turning right: x = x0 + R (1 - cos th),
  // y = y0 + R sin th, th = omega t.
  const double th = kRate_rad_s * kTime_s, r_m = kSpeed_m_s / kRate_rad_s;
  double x[4];
  w->pedestrian_state(0, x);
  EXPECT_NEAR(x[2], th, 1e-9);
  EXPECT_NEAR(x[0], 3 + r_m * (1 - std::cos(th)), 2e-3);
  EXPECT_NEAR(x[1], -2 + r_m * std::sin(th), 2e-3);
  EXPECT_EQ(x[3], kSpeed_m_s);
  const mjtNum* pos = w->data()->mocap_pos;
  const mjtNum* q = w->data()->mocap_quat;
  EXPECT_DOUBLE_EQ(pos[0], x[0]);
  EXPECT_DOUBLE_EQ(pos[1], x[1]);
  // The body's +x (its nose) points along theta: yaw = pi/2 - theta.
  EXPECT_NEAR(std::atan2(2 * q[0] * q[3], 1 - 2 * q[3] * q[3]), kPi / 2 - th, 1e-9);
}

}  // namespace
}  // namespace vigil::test
