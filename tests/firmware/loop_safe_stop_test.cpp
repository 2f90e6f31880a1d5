// SAFE_STOP in the loop, on the fake HAL against the kinematic plant: it
// brakes at its jerk limit whatever the sensors say, and keeps reporting
// what it measures.
#include <gtest/gtest.h>

#include "loop_rig.hpp"

namespace vigil::test {
namespace {

using hal::Mode;
using Rig = LoopRig<>;

OncomingSpec benign() { return planner::scenario::oncoming<double, 150>(0); }

// Brakes to rest at <= decel with <= jerk, in the commands it writes (the
// acceleration they carry as well as their jerk) and in the plant.
void expect_stopped(const Rig& rig, const firmware::LoopConfig& cfg, const char* what) {
  SCOPED_TRACE(what);
  const double tick_s = double(cfg.command_period_us) * 1e-6;
  EXPECT_LE(rig.actuator.max_abs_jerk, cfg.safe_stop_jerk_m_s3 + 1e-12);
  EXPECT_LE(rig.actuator.max_stop_accel_step, cfg.safe_stop_jerk_m_s3 * tick_s + 1e-9)
      << "the commanded acceleration jumped";
  EXPECT_GE(rig.actuator.min_stop_accel, -cfg.safe_stop_decel_m_s2 - 1e-9);
  EXPECT_LT(rig.actuator.min_stop_accel, -1.0) << "never braked";
  const auto& x = rig.plant.state();
  EXPECT_LT(x(3), 0.05) << "not stopped";
  EXPECT_GT(x(3), -0.05) << "reversing";
  EXPECT_GE(x(5), -cfg.safe_stop_decel_m_s2 - 1e-6);
  EXPECT_LT(std::fabs(x(5)), 0.1) << "still braking at rest";
}

// `good_cycles` cycles (INIT's among them) with good sensors, then `fault`
// until the fallbacks run out and the loop is in SAFE_STOP.
void into_safe_stop(Rig& rig, const firmware::LoopConfig& cfg, int good_cycles, Fault fault) {
  ASSERT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::none);
  rig.cycles(good_cycles);
  rig.states.fault = fault;
  rig.cycles(cfg.max_fallback_cycles + 1);
  ASSERT_EQ(rig.loop().mode(), Mode::safe_stop);
}

// The NaN that caused the stop stays: the stop runs on its own dead
// reckoning from the last trusted state (before: a frozen speed and
// acceleration, braking on at -2 m/s^3 until the car reversed at 34 m/s).
TEST(SafeStop, BrakesToRestWhileTheSensorsStayBad) {
  Rig rig;
  firmware::LoopConfig cfg;
  ASSERT_NO_FATAL_FAILURE(into_safe_stop(rig, cfg, 3, Fault::nan_ego));
  EXPECT_GT(rig.plant.state()(3), 2.5);
  rig.cycles(40);
  expect_stopped(rig, cfg, "NaN ego throughout");
}

// READY never got a plan (stale input from its first cycle): the stop
// starts from INIT's measured state (before: from zeros, read as "stopped",
// so it held a car rolling at 3.1 m/s).
TEST(SafeStop, FromReadyWithoutATrustedStateSinceInit) {
  Rig rig;
  firmware::LoopConfig cfg;
  ASSERT_NO_FATAL_FAILURE(into_safe_stop(rig, cfg, 1, Fault::stale));
  rig.cycles(40);
  expect_stopped(rig, cfg, "stale since READY");
}

// An actuator that, unseen by the loop, takes 0.3 m/s^2 off every command
// from the stop's start on (3 m/s^3 for 0.1 s into a plant that integrates
// jerk): the stop, closed on the measured speed and estimating the offset
// near rest, brings the car to rest. Before the estimate it settled at
// v = 0.3 m/s^2 x 0.25 s, rolling back at 7.5 cm/s for good; before the
// law was closed on the speed, it rolled back to -2.7 m/s in 10 s and sped
// up, every command saying a = 0.
TEST(SafeStop, HoldsTheCarAgainstAnUnseenAccelerationOffset) {
  Rig rig;
  firmware::LoopConfig cfg;
  ASSERT_NO_FATAL_FAILURE(into_safe_stop(rig, cfg, 3, Fault::nan_ego));
  rig.states.fault = Fault::none;
  rig.actuator.jerk_bias_m_s3 = -3.0;
  rig.actuator.bias_ticks = 10;
  rig.cycles(100);  // 10 s
  const double v_10s = rig.plant.state()(3);
  rig.cycles(50);
  const double v_15s = rig.plant.state()(3);
  EXPECT_GT(v_10s, -0.1) << "rolling back";
  EXPECT_LT(std::fabs(v_15s), 0.005) << "creeping at a steady speed";
  EXPECT_LE(std::fabs(v_15s), std::fabs(v_10s) + 1e-3) << "speeding up";
}

// The other car goes missing from the measurements: the ego's own state is
// still trusted, so the stop stays closed on it and holds against the same
// unseen offset (on dead reckoning the car would roll back).
TEST(SafeStop, AFaultOnAnotherRoadUserKeepsTheEgosMeasurement) {
  Rig rig;
  firmware::LoopConfig cfg;
  ASSERT_NO_FATAL_FAILURE(into_safe_stop(rig, cfg, 3, Fault::nan_ego));
  rig.states.fault = Fault::missing_agent;
  rig.actuator.jerk_bias_m_s3 = -3.0;
  rig.actuator.bias_ticks = 10;
  const auto rejected = rig.loop().counters().tick_inputs_rejected;
  rig.cycles(100);
  EXPECT_EQ(rig.loop().counters().tick_inputs_rejected, rejected + 1000) << "ticks count it";
  EXPECT_LT(std::fabs(rig.plant.state()(3)), 0.1) << "braked on dead reckoning";
}

// With good sensors the stop keeps publishing states and the separation it
// measures, and stops publishing the plan it abandoned.
TEST(SafeStop, KeepsReportingWhatItMeasures) {
  Rig rig;
  firmware::LoopConfig cfg;
  ASSERT_NO_FATAL_FAILURE(into_safe_stop(rig, cfg, 3, Fault::nan_ego));
  rig.states.fault = Fault::none;
  const unsigned states = rig.telemetry.states, plans = rig.telemetry.plans;
  const auto rejected = rig.loop().counters().rejected_inputs;
  const double separation = rig.telemetry.status.newest().min_separation_m;
  rig.cycles(10);
  EXPECT_EQ(rig.telemetry.states, states + 10);
  EXPECT_EQ(rig.telemetry.plans, plans) << "an abandoned plan published as executed";
  EXPECT_EQ(rig.loop().counters().rejected_inputs, rejected);
  const auto& x = rig.plant.state();
  const double now_m = std::hypot(double(x(0) - x(6)), double(x(1) - x(7)));
  EXPECT_NE(rig.telemetry.status.newest().min_separation_m, separation);
  EXPECT_NEAR(rig.telemetry.status.newest().min_separation_m, now_m, 0.5);
  rig.states.fault = Fault::stale;
  rig.cycles(2);
  EXPECT_EQ(rig.loop().counters().rejected_inputs, rejected + 2) << "rejects in SAFE_STOP";
  EXPECT_EQ(rig.loop().mode(), Mode::safe_stop);
}

}  // namespace
}  // namespace vigil::test
