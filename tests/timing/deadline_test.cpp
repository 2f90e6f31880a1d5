// The loop on the real monotonic clock (posix HAL). Assertions are about
// deadlines with margins wide enough for a loaded 2-core machine: a warm
// oncoming solve takes ~1 ms of its 60 ms budget; an intersection re-solve
// at T_adv 0.5 s (~45 ms of work, 2026-12-23) must be stopped by a 20 ms
// budget within a few of its ~0.4 ms iterations (measured: 0.1-0.6 ms past
// the budget, printed by the test).
#include <gtest/gtest.h>

#include <cstdio>

#include "firmware/planner_loop.hpp"
#include "firmware/plant/kinematic_plant.hpp"
#include "hal/null_telemetry.hpp"
#include "hal/posix/posix_clock.hpp"
#include "hal/software_watchdog.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"

namespace vigil::test {
namespace {

template <typename Spec>
struct RealTimeRig {
  hal::posix::PosixClock clock;
  firmware::KinematicPlant<Spec> plant;
  hal::NullTelemetry telemetry;
  hal::SoftwareWatchdog watchdog{clock, 200000};
  firmware::Hal hal{clock, plant, plant, telemetry, watchdog};
  static firmware::PlannerLoop<Spec>& loop() {
    static firmware::PlannerLoop<Spec> instance;
    return instance;
  }
  bool start(const Spec& spec, const firmware::LoopConfig& cfg) {
    plant.reset(spec, clock);
    return loop().init(hal, spec, cfg) == firmware::PlannerLoop<Spec>::InitError::none;
  }
};

TEST(Deadline, OncomingLoopKeepsItsPeriodAndBudget) {
  using Spec = planner::scenario::OncomingSpec<double, 150>;
  RealTimeRig<Spec> rig;
  firmware::LoopConfig cfg;
  ASSERT_TRUE(rig.start(planner::scenario::oncoming<double, 150>(0), cfg));
  for (int c = 0; c < 21; ++c) rig.loop().run_cycle();
  const hal::LoopCounters& k = rig.loop().counters();
  EXPECT_EQ(rig.loop().mode(), hal::Mode::active);
  EXPECT_EQ(k.overruns, 0u);
  EXPECT_EQ(k.slips, 0u);
  EXPECT_EQ(k.fallbacks, 0u);
  EXPECT_LT(k.solve_us_max, cfg.solve_budget_us / 2) << "warm solves near the budget";
  // Cycle starts stay on the 100 ms grid to within a command period.
  EXPECT_LT(k.jitter_us_max, cfg.command_period_us);
  EXPECT_EQ(k.command_ticks, 200u);
  EXPECT_EQ(rig.watchdog.expiries(), 0u);
}

TEST(Deadline, LongSolveIsStoppedByItsBudgetAndCommandsKeepFlowing) {
  using Spec = planner::scenario::IntersectionSpec<double, 150>;
  RealTimeRig<Spec> rig;
  firmware::LoopConfig cfg;
  cfg.solve_budget_us = 20000;
  ASSERT_TRUE(rig.start(
      planner::scenario::intersection<double, 150>(planner::steps_before(0.5, 0.1)), cfg));
  for (int c = 0; c < 11; ++c) rig.loop().run_cycle();
  const hal::LoopCounters& k = rig.loop().counters();
  std::printf(
      "intersection, 20 ms budget: %u overruns in %u solves, solve max %u us, "
      "%u command ticks, at most %u us late\n",
      unsigned(k.overruns), unsigned(k.solves), unsigned(k.solve_us_max), unsigned(k.command_ticks),
      unsigned(k.command_late_us_max));
  EXPECT_GE(k.overruns, 1u) << "the budget never bound: the test lost its point";
  const std::uint32_t overshoot_bound_us = 15000;  // >30 iterations of this game
  EXPECT_LE(k.solve_us_max, cfg.solve_budget_us + overshoot_bound_us);
  // Ticks that fell inside a solve were served from its deadline polls.
  EXPECT_LE(k.command_late_us_max, overshoot_bound_us);
  EXPECT_EQ(k.command_late, 0u) << "a tick served more than a command period late";
  // Every 10 ms from READY on: 10 cycles after INIT.
  EXPECT_EQ(k.command_ticks, 100u);
  EXPECT_EQ(k.slips, 0u);
  EXPECT_EQ(k.cycles, 11u);
  // Whether 20 ms suffices for this game decides the mode, not the deadline
  // machinery: with too few iterations the loop falls back, and after five
  // such cycles stops safely. Both are fine here.
}

}  // namespace
}  // namespace vigil::test
