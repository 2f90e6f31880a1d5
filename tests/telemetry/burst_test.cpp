// A writer thread that falls behind (held here) fills the ring: the loop's
// publishes are refused, counted in its next status, and cost it nothing;
// once the writer runs again the subscriber sees the gap and the count.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "dds_rig.hpp"
#include "firmware/loop_rig.hpp"
#include "hal/null_telemetry.hpp"

namespace vigil::test {
namespace {

using Rig = LoopRig<>;
using Ring = hal::dds::DdsTelemetry;

hal::dds::DdsTelemetry g_link;

// Wall time of each of n cycles (µs): the fake clock makes the loop run as
// fast as it computes, so these are its work, telemetry included.
std::vector<double> timed_cycles(Rig& rig, int n) {
  std::vector<double> us;
  for (int c = 0; c < n; ++c) {
    const auto t0 = std::chrono::steady_clock::now();
    rig.cycles(1);
    us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  return us;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(TelemetryBurst, FullRingIsCountedNotBlocking) {
  const auto spec = planner::scenario::oncoming<double, 150>(0);
  constexpr int kTimed = 60;
  // Reference: the same cycles into a sink that accepts everything.
  Rig ref;
  hal::NullTelemetry null;
  firmware::Hal ref_hal{ref.clock, ref.states, ref.actuator, null, ref.watchdog};
  ref.plant.reset(spec, ref.clock);
  ASSERT_EQ(ref.loop().init(ref_hal, spec, {}), Rig::Loop::InitError::none);
  ref.cycles(1);
  const double off_us = median(timed_cycles(ref, kTimed));

  std::string error;
  hal::dds::TelemetrySubscriber sub;
  ASSERT_TRUE(sub.start(test_domain(), error)) << error;
  ASSERT_TRUE(g_link.start(test_domain(), error)) << error;
  ASSERT_TRUE(wait_matched(g_link, sub));
  g_link.hold(true);  // the writer thread takes nothing: the rings fill
  Rig rig;
  firmware::Hal hal{rig.clock, rig.states, rig.actuator, g_link, rig.watchdog};
  rig.plant.reset(spec, rig.clock);
  ASSERT_EQ(rig.loop().init(hal, spec, {}), Rig::Loop::InitError::none);
  const int filled = int(Ring::kStatusRing) + 10;  // cycles that overfill the status ring
  rig.cycles(filled);
  EXPECT_EQ(g_link.status_queued(), Ring::kStatusRing);
  const double full_us = median(timed_cycles(rig, kTimed));
  const int n = filled + kTimed;
  ASSERT_EQ(rig.loop().counters().cycles, unsigned(n));
  // Every refusal counted: status, states (one per cycle) and plans (every
  // cycle after INIT) beyond their rings; the 2 mode changes fit.
  const unsigned expected_drops = unsigned(n - int(Ring::kStatusRing)) +
                                  unsigned(n - int(Ring::kStatesRing)) +
                                  unsigned(n - 1 - int(Ring::kPlanRing));
  EXPECT_EQ(rig.loop().counters().telemetry_drops, expected_drops);
  EXPECT_EQ(rig.loop().counters().telemetry_down_cycles, 0u);  // full is not down
  // Refusing costs the loop nothing measurable next to its work (the
  // ratio is generous: a loaded 2-core machine).
  std::printf("median cycle: %.0f us with the ring full, %.0f us into a null sink (ratio %.3f)\n",
              full_us, off_us, full_us / off_us);
  EXPECT_LT(full_us, 1.5 * off_us)
      << "median cycle " << full_us << " us full, " << off_us << " us off";

  // The writer runs again: the queued statuses arrive, then a gap, then
  // statuses that carry the drop count.
  g_link.hold(false);
  rig.cycles(3);
  Received got;
  ASSERT_TRUE(poll_until(sub, got, 10, [&] {
    return !got.status.empty() && got.status.back().seq == unsigned(n + 2);
  })) << got.status.size();
  ASSERT_EQ(got.status.size(), Ring::kStatusRing + 3);
  for (std::size_t i = 0; i < Ring::kStatusRing; ++i) EXPECT_EQ(got.status[i].seq, i);
  const vigil_telemetry_PlannerStatus& after = got.status[Ring::kStatusRing];
  EXPECT_EQ(after.seq, unsigned(n));  // seq kStatusRing .. n-1 were dropped
  EXPECT_GE(after.counters.telemetry_drops, expected_drops);
  g_link.stop();
}

}  // namespace
}  // namespace vigil::test
