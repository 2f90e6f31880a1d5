// The MuJoCo car driven through set_car_targets behaves like the planner's
// bicycle6 (math.md §2): straight at constant speed it keeps its heading
// and line, in a steady turn its yaw rate is v / L tan(phi), and its inner
// loops settle a step without overshoot.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/dynamics/bicycle6.hpp"
#include "sim_rig.hpp"

namespace vigil::test {
namespace {

using Bicycle = planner::Bicycle6<double>;

Bicycle::State state_of(const sim::World& w) {
  double x[6];
  w.car_state(0, x);
  Bicycle::State s;
  s << x[0], x[1], x[2], x[3], x[4], x[5];
  return s;
}

// Straight at 5 m/s on an arbitrary heading (0.7 rad, so the heading
// convention is exercised): after 5 s of spin-up from rest, over 10 s.
// Tolerances: heading 1e-3 rad, cross-track 1 cm, speed 0.5 %, position
// 5 cm from the bicycle model run at the measured speed. Measured: heading
// change 2e-15 rad, cross-track 4e-12 m, speed 4.9955-4.9956 m/s (the
// tyres' give, 0.09 % below target), position 4e-12 m from the model.
TEST(CarTracksBicycle, StraightAtConstantSpeedKeepsHeadingLineAndSpeed) {
  constexpr double kTheta_rad = 0.7, kTarget_m_s = 5;
  auto w = one_car_world(kTheta_rad, 0);
  ASSERT_TRUE(w);
  w->set_car_targets(0, 0, kTarget_m_s);
  run_for(*w, 5);
  const Bicycle::State x0 = state_of(*w);
  const double ux = std::sin(kTheta_rad), uy = std::cos(kTheta_rad);  // forward
  double v_sum = 0;
  const int n = steps_in(*w, 10);
  for (int k = 0; k < n; ++k) {
    w->step();
    const Bicycle::State x = state_of(*w);
    const double cross_m = (x(0) - x0(0)) * uy - (x(1) - x0(1)) * ux;
    ASSERT_NEAR(x(2), kTheta_rad, 1e-3) << "heading, step " << k;
    ASSERT_NEAR(cross_m, 0, 0.01) << "cross-track drift, step " << k;
    ASSERT_NEAR(x(3), kTarget_m_s, 0.025) << "speed (0.5 %), step " << k;
    v_sum += x(3);
  }
  // The bicycle model from x0 at the measured mean speed, straight:
  // p(t) = p0 + v t (sin theta, cos theta).
  const double v_mean = v_sum / n, t_s = n * w->model()->opt.timestep;
  const Bicycle::State x = state_of(*w);
  EXPECT_NEAR(x(0), x0(0) + v_mean * t_s * ux, 0.05);
  EXPECT_NEAR(x(1), x0(1) + v_mean * t_s * uy, 0.05);
}

// Steady turns: the yaw rate over 10 s (after 3 s to settle) against the
// bicycle model's theta' = v / L tan(phi) at the measured mean speed and
// the commanded phi. Tolerance 2 % (the brief allowed 10-15 %). Measured
// errors: +-0.1 rad at 5 m/s -0.004 %; 0.45 rad at 5 m/s (2.9 m/s^2
// lateral) -0.009 %; 0.6 rad at 3 m/s -0.005 %; 0.12 rad at 10 m/s
// (3 m/s^2) -0.011 %. Knuckles within 1e-4 rad of the target, speed 1.2 %
// below it in the tightest turn (0.6 rad).
struct Turn {
  double speed_m_s, steer_rad;
};
class CarTurns : public ::testing::TestWithParam<Turn> {};

TEST_P(CarTurns, YawRateIsTheBicycleModels) {
  const Turn turn = GetParam();
  auto w = one_car_world(0, turn.speed_m_s);
  ASSERT_TRUE(w);
  w->set_car_targets(0, turn.steer_rad, turn.speed_m_s);
  run_for(*w, 3);
  const Bicycle::State x0 = state_of(*w);
  const double t0_s = w->time_s();
  double v_sum = 0;
  const int n = steps_in(*w, 10);
  for (int k = 0; k < n; ++k) {
    w->step();
    v_sum += state_of(*w)(3);
  }
  const Bicycle::State x = state_of(*w);
  const double yaw_rate = (x(2) - x0(2)) / (w->time_s() - t0_s);
  Bicycle::State at = x;
  at(3) = v_sum / n;
  at(4) = turn.steer_rad;
  const double bicycle_yaw_rate = Bicycle{}.derivative(at, Bicycle::Control::Zero())(2);
  EXPECT_NEAR(yaw_rate, bicycle_yaw_rate, 0.02 * std::abs(bicycle_yaw_rate));
  EXPECT_NEAR(x(4), turn.steer_rad, 0.01 * std::abs(turn.steer_rad)) << "knuckles reach the target";
  EXPECT_NEAR(x(3), turn.speed_m_s, 0.03 * turn.speed_m_s) << "speed, 3 % (cornering drag)";
  // Positive phi turns right: theta grows, and from north the car bends
  // east (on the circle x = R (1 - cos theta) >= 0, seen after 3 s).
  EXPECT_EQ(yaw_rate > 0, turn.steer_rad > 0);
  EXPECT_EQ(x0(0) > 0, turn.steer_rad > 0);
}

INSTANTIATE_TEST_SUITE_P(Steady, CarTurns,
                         ::testing::Values(Turn{5, 0.1}, Turn{5, -0.1}, Turn{5, 0.45}, Turn{3, 0.6},
                                           Turn{10, 0.12}));

// A step in speed target settles without oscillation: 0 -> 5 m/s from
// rest. Measured: acceleration clipped at 3.7 m/s^2 for ~1.1 s, then a
// ~0.4 s lag; 0.75 % short at 2.5 s, 0.28 % at 3 s, never above the
// target, speed never falling on the way.
TEST(CarTracksBicycle, SpeedStepSettlesWithoutOvershoot) {
  auto w = one_car_world(0, 0);
  ASSERT_TRUE(w);
  w->set_car_targets(0, 0, 5);
  double v_max = 0, v_prev = 0;
  int reversals = 0;
  const int n = steps_in(*w, 6);
  for (int k = 0; k < n; ++k) {
    w->step();
    const Bicycle::State x = state_of(*w);
    v_max = std::max(v_max, x(3));
    reversals += x(3) < v_prev - 1e-6;  // speed never drops on the way up
    v_prev = x(3);
    // The drive's clip (3.7 m/s^2 steady) and its first 20 ms, when the
    // chassis squats onto the tyres and the rear axle leads the mass
    // centre (measured peak 4.12 m/s^2 at 4 ms).
    ASSERT_LE(x(5), 4.25) << "acceleration near the drive's clip, step " << k;
    if (w->time_s() >= 3.0) {
      ASSERT_NEAR(x(3), 5, 0.05) << "settled within 1 % by 3 s";
    }
  }
  EXPECT_LE(v_max, 5.0);
  EXPECT_EQ(reversals, 0);
}

// A steering step settles without overshoot: 0 -> 0.3 rad at 5 m/s.
// Measured: 90 % at 0.18 s, maximum 0.29998 rad.
TEST(CarTracksBicycle, SteeringStepSettlesWithoutOvershoot) {
  auto w = one_car_world(0, 5);
  ASSERT_TRUE(w);
  w->set_car_targets(0, 0.3, 5);
  double phi_max = 0;
  for (int k = steps_in(*w, 1); k > 0; --k) {
    w->step();
    phi_max = std::max(phi_max, state_of(*w)(4));
    if (w->time_s() >= 0.3) {
      ASSERT_NEAR(state_of(*w)(4), 0.3, 0.015) << "within 5 % by 0.3 s";
    }
  }
  EXPECT_LE(phi_max, 0.3 * 1.005);
}

// Commands beyond the steering limit stop there, as the planner's bound
// |phi| <= 0.6 does.
TEST(CarTracksBicycle, SteeringIsClippedAtTheLimit) {
  auto w = one_car_world(0, 2);
  ASSERT_TRUE(w);
  w->set_car_targets(0, -1.0, 2);
  run_for(*w, 1);
  EXPECT_NEAR(state_of(*w)(4), -0.6, 0.005);
}

}  // namespace
}  // namespace vigil::test
