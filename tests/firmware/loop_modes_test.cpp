// The planner loop's modes, input rejection, fallback, safe stop and
// counters, on the fake HAL (a hand-stepped clock) against the kinematic
// plant. Each transition of INIT -> READY -> ACTIVE <-> DEGRADED -> SAFE_STOP.
#include <gtest/gtest.h>

#include <cstdio>

#include "loop_rig.hpp"

namespace vigil::test {
namespace {

using hal::Mode;
using Rig = LoopRig<>;

OncomingSpec benign() { return planner::scenario::oncoming<double, 150>(0); }

TEST(PlannerLoop, InitSolvesOnceThenReadyThenActive) {
  Rig rig;
  ASSERT_EQ(rig.start(benign()), Rig::Loop::InitError::none);
  EXPECT_EQ(rig.loop().mode(), Mode::init);
  rig.cycles(1);
  EXPECT_EQ(rig.loop().mode(), Mode::ready);
  EXPECT_EQ(rig.actuator.count, 0u);  // not in control during INIT
  EXPECT_TRUE(rig.telemetry.status.newest().solved);  // INIT's own solve
  rig.cycles(1);
  EXPECT_EQ(rig.loop().mode(), Mode::active);
  EXPECT_EQ(rig.loop().last_status(), planner::SolveStatus::converged);
  EXPECT_TRUE(rig.loop().plan().valid);  // released within the cycle
  EXPECT_EQ(rig.events_of(hal::EventCode::mode_change), 2);
  EXPECT_EQ(rig.telemetry.events.newest().mode, Mode::active);
  EXPECT_EQ(rig.telemetry.events.newest().from, Mode::ready);
}

TEST(PlannerLoop, CommandsAtTheCommandRateAndWatchdogEveryCycle) {
  Rig rig;
  ASSERT_EQ(rig.start(benign()), Rig::Loop::InitError::none);
  rig.cycles(6);
  // INIT writes nothing; then 10 command ticks per 100 ms cycle.
  EXPECT_EQ(rig.actuator.count, 50u);
  EXPECT_EQ(rig.loop().counters().command_ticks, 50u);
  EXPECT_EQ(rig.watchdog.kicks(), 6u);
  EXPECT_EQ(rig.telemetry.status.total, 6u);
  EXPECT_EQ(rig.telemetry.status.newest().seq, 5u);
  EXPECT_EQ(rig.loop().counters().slips, 0u);
  EXPECT_EQ(rig.loop().counters().overruns, 0u);
}

class RejectedInput : public ::testing::TestWithParam<std::pair<Fault, hal::RejectReason>> {};

TEST_P(RejectedInput, IsCountedNeverSolvedAndFallsBackThenRecovers) {
  const auto [fault, reason] = GetParam();
  Rig rig;
  ASSERT_EQ(rig.start(benign()), Rig::Loop::InitError::none);
  rig.cycles(3);
  ASSERT_EQ(rig.loop().mode(), Mode::active);
  const auto solves = rig.loop().counters().solves;
  rig.states.fault = fault;
  rig.cycles(1);
  const hal::LoopCounters& c = rig.loop().counters();
  EXPECT_EQ(c.solves, solves) << "a rejected input reached the solver";
  EXPECT_FALSE(rig.loop().solved_this_cycle());
  EXPECT_FALSE(rig.telemetry.status.newest().solved)
      << "the status passes the last solve off as new";
  EXPECT_EQ(c.rejected_inputs, 1u);
  EXPECT_EQ(c.rejected_by_reason[int(reason)], 1u);
  EXPECT_EQ(c.tick_inputs_rejected, 10u) << "the cycle's 10 command ticks read the same fault";
  EXPECT_EQ(rig.loop().mode(), Mode::degraded);
  EXPECT_EQ(c.fallbacks, 1u);
  EXPECT_FALSE(rig.actuator.last.safe_stop);
  EXPECT_TRUE(std::isfinite(rig.actuator.last.steer_rate_rad_s));
  EXPECT_TRUE(std::isfinite(rig.actuator.last.jerk_m_s3));
  rig.states.fault = Fault::none;
  rig.cycles(1);
  EXPECT_EQ(rig.loop().mode(), Mode::active);
  EXPECT_EQ(rig.loop().counters().solves, solves + 1);
  EXPECT_TRUE(rig.telemetry.status.newest().solved);
  EXPECT_EQ(rig.loop().counters().tick_inputs_rejected, 10u);
}

INSTANTIATE_TEST_SUITE_P(
    EveryReason, RejectedInput,
    ::testing::Values(std::pair{Fault::nan_ego, hal::RejectReason::non_finite},
                      std::pair{Fault::stale, hal::RejectReason::stale},
                      std::pair{Fault::missing_agent, hal::RejectReason::agent_missing},
                      std::pair{Fault::not_valid, hal::RejectReason::not_valid},
                      std::pair{Fault::wrong_dim, hal::RejectReason::wrong_dim},
                      std::pair{Fault::out_of_range, hal::RejectReason::out_of_range},
                      std::pair{Fault::read_fails, hal::RejectReason::read_failed}));

TEST(PlannerLoop, BoundedFallbacksThenSafeStopBrakesAwayFromTheOtherCar) {
  Rig rig;
  firmware::LoopConfig cfg;
  ASSERT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::none);
  rig.cycles(3);
  rig.states.fault = Fault::nan_ego;
  rig.cycles(cfg.max_fallback_cycles);
  EXPECT_EQ(rig.loop().mode(), Mode::degraded);
  rig.cycles(1);
  EXPECT_EQ(rig.loop().mode(), Mode::safe_stop);
  EXPECT_EQ(rig.loop().counters().fallbacks, unsigned(cfg.max_fallback_cycles));
  rig.states.fault = Fault::none;  // SAFE_STOP is latched
  const double v0 = rig.plant.state()(3);
  const auto solves = rig.loop().counters().solves;
  rig.cycles(30);  // 3 s: from ~3 m/s at <= 3 m/s^2 with a 10 m/s^3 jerk limit
  EXPECT_EQ(rig.loop().mode(), Mode::safe_stop);
  EXPECT_EQ(rig.loop().counters().solves, solves) << "SAFE_STOP does not plan";
  EXPECT_FALSE(rig.telemetry.status.newest().solved);
  EXPECT_GT(rig.actuator.safe_stop_count, 250u);
  EXPECT_LE(rig.actuator.max_abs_jerk, cfg.safe_stop_jerk_m_s3 + 1e-12);
  const auto& x = rig.plant.state();
  EXPECT_GT(v0, 2.5);
  EXPECT_LT(x(3), 0.05) << "not stopped";
  EXPECT_GT(x(3), -0.05) << "reversing";
  EXPECT_GE(x(5), -cfg.safe_stop_decel_m_s2 - 1e-6);
  // The oncoming car is in the lane to the left (x = -1.5): the stop ends
  // right of the centre line (x = 1.5), inside the lane bound of 2.5 m. From
  // 3 m/s at the 10 m/s^3 jerk limit the car stops within about 2 m, in
  // which it moves 0.11 m across (0.49 m in 4 m at the former 2 m/s^3).
  EXPECT_GT(x(0), 1.5 + 0.05) << "did not pull away from the other car";
  EXPECT_LT(x(0), 1.5 + cfg.safe_stop_offset_m) << "past its stopping line";
}

TEST(PlannerLoop, ReadyWithoutAnyUsablePlanGoesToSafeStop) {
  Rig rig;
  firmware::LoopConfig cfg;
  ASSERT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::none);
  rig.cycles(1);
  ASSERT_EQ(rig.loop().mode(), Mode::ready);
  rig.states.fault = Fault::stale;
  rig.cycles(cfg.max_fallback_cycles);
  EXPECT_EQ(rig.loop().mode(), Mode::ready);
  EXPECT_EQ(rig.loop().counters().fallbacks, 0u);  // nothing to fall back on
  rig.cycles(1);
  EXPECT_EQ(rig.loop().mode(), Mode::safe_stop);
}

// Before its first plan the loop holds what the car is doing: its wheels'
// angle, and the acceleration last commanded (none yet: zero, not the
// measured one). Old code commanded a straight wheel: a step for a car
// handed over with its wheels turned.
TEST(PlannerLoop, ReadyBeforeAnyPlanHoldsTheSteeringAndAcceleration) {
  Rig rig;
  OncomingSpec spec = benign();
  spec.x0(4) = 0.2;  // phi (rad)
  spec.x0(5) = 0.5;  // a (m/s^2)
  ASSERT_EQ(rig.start(spec), Rig::Loop::InitError::none);
  rig.cycles(1);
  ASSERT_EQ(rig.loop().mode(), Mode::ready);
  rig.states.fault = Fault::stale;  // no plan can be made: ticks dead-reckon
  rig.cycles(1);
  ASSERT_EQ(rig.loop().mode(), Mode::ready);
  ASSERT_FALSE(rig.loop().plan().valid);
  ASSERT_GT(rig.actuator.count, 0u);
  EXPECT_DOUBLE_EQ(rig.actuator.last.steer_rad, 0.2);
  EXPECT_EQ(rig.actuator.last.accel_m_s2, 0.0);
  EXPECT_EQ(rig.actuator.last.steer_rate_rad_s, 0.0);
  EXPECT_EQ(rig.actuator.last.jerk_m_s3, 0.0);
  EXPECT_FALSE(rig.actuator.last.safe_stop);
}

// An overloaded CPU: every clock read costs more than the solve budget, so
// each solve meets its deadline before its first iteration. Nothing usable:
// counted as overruns, and the previous plan keeps running. The slow clock
// carries the world about 14 s on, so the other car starts far enough away
// (200 m) that the game is still the benign one when the clock recovers.
TEST(PlannerLoop, DeadlineWithoutAnIterateFallsBack) {
  Rig rig;
  firmware::LoopConfig cfg;
  cfg.max_state_age_us = 10000000;  // the slow clock must not make inputs stale
  OncomingSpec spec = benign();
  spec.x0(7) = 200.0;
  ASSERT_EQ(rig.start(spec, cfg), Rig::Loop::InitError::none);
  rig.cycles(3);
  ASSERT_EQ(rig.loop().mode(), Mode::active);
  rig.clock.set_cost_per_read_us(cfg.solve_budget_us + 1000);
  rig.cycles(1);
  EXPECT_EQ(rig.loop().last_status(), planner::SolveStatus::deadline);
  EXPECT_EQ(rig.loop().last_stats().iterations, 0);
  EXPECT_EQ(rig.loop().counters().overruns, 1u);
  EXPECT_EQ(rig.loop().mode(), Mode::degraded);
  EXPECT_EQ(rig.events_of(hal::EventCode::overrun), 1);
  EXPECT_GE(rig.loop().counters().fallbacks, 1u);
  rig.clock.set_cost_per_read_us(0);
  rig.cycles(2);
  EXPECT_EQ(rig.loop().mode(), Mode::active);
}

// A solve its budget binds must be done by the plan's release, not one
// iteration after it: the ticks from the release on wait for it. The fake
// clock makes the solve's time its count of clock reads (40 us each), so
// the test is exact. Oncoming at T_adv 2.5 s has no feasible plan and runs
// every solve to its budget. Old code polled against the release itself:
// solve max 61.32 ms against the 60 ms budget (now 57.84 ms on x86-64,
// 58.36 ms under qemu-aarch64).
TEST(PlannerLoop, ABudgetBoundSolveEndsBeforeItsRelease) {
  Rig rig;
  firmware::LoopConfig cfg;
  cfg.max_state_age_us = 10000000;  // the costly clock must not make inputs stale
  ASSERT_EQ(rig.start(planner::scenario::oncoming<double, 150>(25), cfg),
            Rig::Loop::InitError::none);
  rig.cycles(1);  // INIT's solve is not deadline-bound
  rig.clock.set_cost_per_read_us(40);
  rig.cycles(4);
  const hal::LoopCounters& k = rig.loop().counters();
  std::printf("budget-bound solves: %u overruns, solve max %u us of %u\n", unsigned(k.overruns),
              unsigned(k.solve_us_max), unsigned(cfg.solve_budget_us));
  ASSERT_GE(k.overruns, 3u) << "the budget never bound: the test lost its point";
  EXPECT_LE(k.solve_us_max, cfg.solve_budget_us);
  EXPECT_EQ(k.slips, 0u);
}

TEST(PlannerLoop, InfeasiblePlanIsExecutedAndFlagged) {
  Rig rig;
  OncomingSpec spec = benign();
  // The cars 3.6 m apart, inside the 5 m proximity bound, and just past each
  // other: no plan meets the row at step 0, and every one keeps clear of
  // where the other car is going (firmware/benign_clearance.hpp).
  spec.x0(1) = 1.0;
  spec.x0(7) = -1.0;
  ASSERT_EQ(rig.start(spec), Rig::Loop::InitError::none);
  // Some of the warm re-solves that follow break a conduct row and are
  // refused (DEGRADED keeps the flagged plan); the loop stays in control.
  rig.cycles(4);
  EXPECT_TRUE(rig.loop().mode() == Mode::active || rig.loop().mode() == Mode::degraded);
  EXPECT_GE(rig.loop().counters().infeasible_plans, 1u);
  EXPECT_TRUE(rig.loop().plan().infeasible);
  EXPECT_GE(rig.events_of(hal::EventCode::infeasible_plan), 1);
  EXPECT_GT(rig.actuator.count, 0u);
}

// One iteration from a car at 9.5 m/s still accelerating at 5 m/s^2: the
// plan's speed overshoots the 10 m/s row by tens of m/s. Its status
// (max_iterations, one iteration done) would pass; its conduct does not.
TEST(PlannerLoop, UnconvergedPlanBreakingConductRowsIsRefused) {
  Rig rig;
  OncomingSpec spec = benign();
  spec.x0(3) = 9.5;
  spec.x0(5) = 5.0;
  firmware::LoopConfig cfg;
  cfg.max_iterations = 1;
  ASSERT_EQ(rig.start(spec, cfg), Rig::Loop::InitError::none);
  rig.cycles(1);  // INIT does not wait for a usable guess: the car may be moving
  EXPECT_EQ(rig.loop().mode(), Mode::ready);
  rig.cycles(3);
  EXPECT_NE(rig.loop().last_status(), planner::SolveStatus::converged);
  EXPECT_EQ(rig.loop().mode(), Mode::ready);
  EXPECT_FALSE(rig.loop().plan().valid);
  EXPECT_EQ(rig.loop().counters().infeasible_plans, 0u);
  // Each refusal says why, in the counters and as an event.
  const auto& refused = rig.loop().counters().refused_by_reason;
  EXPECT_EQ(refused[int(hal::PlanRefusal::conduct)], 3u);
  EXPECT_EQ(rig.events_of(hal::EventCode::plan_refused), 3);
  EXPECT_EQ(rig.telemetry.events.newest().detail, std::uint32_t(hal::PlanRefusal::conduct));
  rig.cycles(cfg.max_fallback_cycles);
  EXPECT_EQ(rig.loop().mode(), Mode::safe_stop);
}

// A converged plan is refused too when the ego's body would close on
// another's benign prediction (firmware/body_clearance.hpp). With a margin
// wider than the road every plan that brings the cars closer is, and the
// refusals say so; with the default margin the same game is driven.
TEST(PlannerLoop, PlanClosingOnAnotherBodyIsRefusedAndSaysWhy) {
  Rig rig;
  firmware::LoopConfig cfg;
  cfg.body_margin_m = 100.0;
  ASSERT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::none);
  rig.cycles(4);
  EXPECT_EQ(rig.loop().last_status(), planner::SolveStatus::converged);
  EXPECT_FALSE(rig.loop().plan().valid);
  const auto& refused = rig.loop().counters().refused_by_reason;
  EXPECT_EQ(refused[int(hal::PlanRefusal::body_clearance)], 3u);
  EXPECT_EQ(rig.events_of(hal::EventCode::plan_refused), 3);
  EXPECT_EQ(rig.telemetry.events.newest().detail, std::uint32_t(hal::PlanRefusal::body_clearance));

  Rig driven;
  ASSERT_EQ(driven.start(benign()), Rig::Loop::InitError::none);
  driven.cycles(4);
  EXPECT_TRUE(driven.loop().plan().valid);
  EXPECT_EQ(driven.events_of(hal::EventCode::plan_refused), 0);
}

// The same start with the full budget converges: the refusal above is the
// conduct test, not the start state.
TEST(PlannerLoop, SameStartWithFullBudgetIsExecuted) {
  Rig rig;
  OncomingSpec spec = benign();
  spec.x0(3) = 9.5;
  spec.x0(5) = 5.0;
  ASSERT_EQ(rig.start(spec), Rig::Loop::InitError::none);
  rig.cycles(3);
  EXPECT_TRUE(rig.loop().plan().valid);
  EXPECT_GT(rig.actuator.count, 0u);
}

TEST(PlannerLoop, LateCyclesAreCountedAsSlips) {
  Rig rig;
  ASSERT_EQ(rig.start(benign()), Rig::Loop::InitError::none);
  rig.cycles(3);
  rig.clock.advance_us(350000);  // the loop was held off for 3.5 periods
  rig.cycles(1);
  EXPECT_EQ(rig.loop().counters().slips, 3u);
  EXPECT_EQ(rig.events_of(hal::EventCode::slip), 1);
  EXPECT_GT(rig.loop().counters().jitter_us_max, 300000u);
}

TEST(PlannerLoop, TelemetryLinkDownIsCountedAndTheLoopRunsOn) {
  Rig rig;
  rig.telemetry.down = true;
  ASSERT_EQ(rig.start(benign()), Rig::Loop::InitError::none);
  rig.cycles(4);
  EXPECT_EQ(rig.loop().mode(), Mode::active);
  // Refused: 4 status frames, 2 mode changes, 4 measured-state frames and
  // the plans of the 3 cycles after INIT.
  EXPECT_EQ(rig.loop().counters().telemetry_drops, 13u);
  EXPECT_EQ(rig.loop().counters().telemetry_down_cycles, 4u);
}

// Frames the sink took and its link then lost reach the status counters.
TEST(PlannerLoop, FramesTheLinkLostAfterTakingThemAreCounted) {
  Rig rig;
  ASSERT_EQ(rig.start(benign()), Rig::Loop::InitError::none);
  rig.cycles(2);
  EXPECT_EQ(rig.telemetry.status.newest().counters.telemetry_lost, 0u);
  rig.telemetry.lost = 7;
  rig.cycles(1);
  EXPECT_EQ(rig.telemetry.status.newest().counters.telemetry_lost, 7u);
  EXPECT_EQ(rig.loop().counters().telemetry_drops, 0u);
}

TEST(PlannerLoop, PublishesOnePlanAndOneStateFramePerCycle) {
  Rig rig;
  ASSERT_EQ(rig.start(benign()), Rig::Loop::InitError::none);
  rig.cycles(5);
  EXPECT_EQ(rig.telemetry.states, 5u);  // INIT's read included
  EXPECT_EQ(rig.telemetry.plans, 4u);   // INIT's guess is not a plan
  const hal::TrajectoryFrame& p = rig.telemetry.last_plan;
  EXPECT_EQ(p.seq, 3u);
  EXPECT_EQ(p.players, 2);
  EXPECT_EQ(p.knots, 16);
  EXPECT_EQ(p.knot_dt_us, 1000000u);  // every 10th of 150 steps of 0.1 s
  EXPECT_EQ(p.time_us, rig.telemetry.status.newest().time_us);
  // The first knot is the plan's x_0: the ego's measured position.
  const hal::StatesFrame& m = rig.telemetry.last_states;
  EXPECT_NEAR(p.agent[0].x_m[0], m.states.agent[0].x[0], 1e-9);
  EXPECT_NEAR(p.agent[0].y_m[0], m.states.agent[0].x[1], 1e-9);
  EXPECT_EQ(rig.loop().counters().telemetry_drops, 0u);
  EXPECT_EQ(rig.loop().counters().telemetry_down_cycles, 0u);
}

TEST(PlannerLoop, PlanRunningOutOfHorizonGoesToSafeStop) {
  Rig rig;
  firmware::LoopConfig cfg;
  cfg.max_fallback_cycles = 1000;  // only the horizon bounds the fallback
  ASSERT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::none);
  rig.cycles(3);
  rig.states.fault = Fault::read_fails;
  rig.cycles(140);
  EXPECT_EQ(rig.loop().mode(), Mode::degraded);
  rig.cycles(20);
  EXPECT_EQ(rig.loop().mode(), Mode::safe_stop);
}

TEST(PlannerLoop, BadConfigurationIsRefused) {
  Rig rig;
  firmware::LoopConfig cfg;
  cfg.command_period_us = 30000;  // not a divisor of 100 ms
  EXPECT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::config);
  EXPECT_EQ(rig.loop().config_error(), firmware::ConfigError::command_not_divisor);
  cfg = {};
  cfg.replan_period_us = 150000;  // 1.5 planner steps
  cfg.command_period_us = 10000;
  EXPECT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::config);
  cfg = {};
  cfg.solve_budget_us = 95000;  // leaves less than a command period
  EXPECT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::config);
  EXPECT_EQ(rig.loop().config_error(), firmware::ConfigError::budget_too_long);
  cfg = {};
  cfg.safe_stop_offset_m = 2.5;  // the ego's lane row allows 2.5 m: not inside it
  EXPECT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::config);
  EXPECT_EQ(rig.loop().config_error(), firmware::ConfigError::stop_offset_outside_lane);
  cfg.safe_stop_offset_m = -0.1;
  EXPECT_EQ(rig.start(benign(), cfg), Rig::Loop::InitError::config);
  EXPECT_EQ(rig.loop().config_error(), firmware::ConfigError::bad_bound);
  rig.cycles(3);  // a refused loop does nothing
  EXPECT_EQ(rig.actuator.count, 0u);
  EXPECT_EQ(rig.loop().counters().cycles, 0u);
}

}  // namespace
}  // namespace vigil::test
