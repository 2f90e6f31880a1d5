// A writer thread that falls behind (held here) fills the ring: the loop's
// publishes are refused, counted in its next status, and cost it nothing;
// once the writer runs again the subscriber sees the gap and the count.
// Timing is read inside the cycles themselves, so it holds under ctest -j2.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "dds_rig.hpp"
#include "firmware/loop_rig.hpp"

namespace vigil::test {
namespace {

using Rig = LoopRig<>;
using Ring = hal::dds::DdsTelemetry;
using SteadyClock = std::chrono::steady_clock;

hal::dds::DdsTelemetry g_link;

// Forwards to the link and adds up the wall time spent inside its calls, so
// a cycle's telemetry cost is measured in that same cycle: a ratio of two
// runs taken at different moments moved with the machine's load (ctest -j2
// put another suite beside one of them).
class TimedSink final : public hal::TelemetrySink {
 public:
  explicit TimedSink(hal::TelemetrySink& inner) : inner_(inner) {}
  bool publish(const hal::StatusFrame& f) override { return timed(f); }
  bool publish(const hal::EventFrame& f) override { return timed(f); }
  bool publish(const hal::TrajectoryFrame& f) override { return timed(f); }
  bool publish(const hal::StatesFrame& f) override { return timed(f); }
  bool link_up() const override { return inner_.link_up(); }
  double spent_us = 0;

 private:
  template <typename Frame>
  bool timed(const Frame& f) {
    const auto t0 = SteadyClock::now();
    const bool ok = inner_.publish(f);
    spent_us += std::chrono::duration<double, std::micro>(SteadyClock::now() - t0).count();
    return ok;
  }
  hal::TelemetrySink& inner_;
};

struct CycleTimes {
  std::vector<double> cycle_us, sink_us;
};

// Wall time of each of n cycles and of its telemetry calls (µs): the fake
// clock makes the loop run as fast as it computes.
CycleTimes timed_cycles(Rig& rig, TimedSink& sink, int n) {
  CycleTimes t;
  for (int c = 0; c < n; ++c) {
    sink.spent_us = 0;
    const auto t0 = SteadyClock::now();
    rig.cycles(1);
    t.cycle_us.push_back(
        std::chrono::duration<double, std::micro>(SteadyClock::now() - t0).count());
    t.sink_us.push_back(sink.spent_us);
  }
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

TEST(TelemetryBurst, FullRingIsCountedNotBlocking) {
  const auto spec = planner::scenario::oncoming<double, 150>(0);
  constexpr int kTimed = 60;
  std::string error;
  hal::dds::TelemetrySubscriber sub;
  ASSERT_TRUE(sub.start(test_domain(), error)) << error;
  ASSERT_TRUE(g_link.start(test_domain(), error)) << error;
  ASSERT_TRUE(wait_matched(g_link, sub));
  g_link.hold(true);  // the writer thread takes nothing: the rings fill
  Rig rig;
  TimedSink sink(g_link);
  firmware::Hal hal{rig.clock, rig.states, rig.actuator, sink, rig.watchdog};
  rig.plant.reset(spec, rig.clock);
  ASSERT_EQ(rig.loop().init(hal, spec, {}), Rig::Loop::InitError::none);
  const int filled = int(Ring::kStatusRing) + 10;  // cycles that overfill the status ring
  rig.cycles(filled);
  EXPECT_EQ(g_link.status_queued(), Ring::kStatusRing);
  const CycleTimes full = timed_cycles(rig, sink, kTimed);
  const int n = filled + kTimed;
  ASSERT_EQ(rig.loop().counters().cycles, unsigned(n));
  // Every refusal counted: status, states (one per cycle) and plans (every
  // cycle after INIT) beyond their rings; the 2 mode changes fit.
  const unsigned expected_drops = unsigned(n - int(Ring::kStatusRing)) +
                                  unsigned(n - int(Ring::kStatesRing)) +
                                  unsigned(n - 1 - int(Ring::kPlanRing));
  EXPECT_EQ(rig.loop().counters().telemetry_drops, expected_drops);
  EXPECT_EQ(rig.loop().counters().telemetry_down_cycles, 0u);  // full is not down
  // Refusing costs the loop nothing next to its work: four refused ring
  // pushes (well under a microsecond) against a warm re-solve (about a
  // millisecond). A sink that waited for the held writer would take it all.
  const double cycle_us = median(full.cycle_us), sink_us = median(full.sink_us);
  const double worst_sink_us = *std::max_element(full.sink_us.begin(), full.sink_us.end());
  std::printf("ring full: median cycle %.0f us, of which %.2f us in the sink (worst %.1f us)\n",
              cycle_us, sink_us, worst_sink_us);
  EXPECT_LT(sink_us, 0.02 * cycle_us)
      << "median cycle " << cycle_us << " us, " << sink_us << " us of it in telemetry calls";

  // The writer runs again: the queued statuses arrive, then a gap, then
  // statuses that carry the drop count.
  g_link.hold(false);
  // The next statuses must find room: until the writer has taken the queued
  // ones the ring is still full and the first of them would be refused too
  // (under load, 130 statuses arrived instead of 131).
  const auto drain_end = SteadyClock::now() + std::chrono::seconds(10);
  while (g_link.status_queued() != 0 && SteadyClock::now() < drain_end)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(g_link.status_queued(), 0u);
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
