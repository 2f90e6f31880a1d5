// 1,000 cycles of the planner loop publishing into the live DDS link
// allocate nothing on the loop's thread; the writer thread, which calls
// dds_write, may (architecture.md). The counting hooks (tests/support)
// count on the arming thread only; a planted Cyclone call on that thread
// shows they see what DDS would do there.
#include "support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include "dds_rig.hpp"
#include "firmware/loop_rig.hpp"

namespace vigil::test {
namespace {

using Rig = LoopRig<>;

hal::dds::DdsTelemetry g_link;  // rings of ~100 KiB: static, as on a target

TEST(LoopNoHeapDds, ThousandCyclesWithTelemetryOnAllocateNothingOnTheLoopThread) {
  std::string error;
  hal::dds::TelemetrySubscriber sub;
  ASSERT_TRUE(sub.start(test_domain(), error)) << error;
  ASSERT_TRUE(g_link.start(test_domain(), error)) << error;
  ASSERT_TRUE(wait_matched(g_link, sub));
  Rig rig;
  firmware::Hal hal{rig.clock, rig.states, rig.actuator, g_link, rig.watchdog};
  const auto spec = planner::scenario::oncoming<double, 150>(0);
  rig.plant.reset(spec, rig.clock);
  ASSERT_EQ(rig.loop().init(hal, spec, {}), Rig::Loop::InitError::none);
  rig.cycles(1);  // INIT
  AllocationCounts c;
  {
    NoHeapRegion region;
    rig.cycles(1000);
    c = region.disarm();
  }
  EXPECT_EQ(c.total(), 0) << "news " << c.news << " mallocs " << c.mallocs;
  EXPECT_EQ(rig.loop().counters().cycles, 1001u);
  EXPECT_EQ(rig.loop().mode(), hal::Mode::active);
  EXPECT_EQ(rig.loop().counters().telemetry_down_cycles, 0u);

  // DDS really carried the run: what the writer wrote, the subscriber got.
  g_link.stop();
  Received got;
  poll_until(sub, got, 5, [&] { return got.status.size() >= g_link.status_written(); });
  EXPECT_GT(g_link.status_written(), 0u);
  EXPECT_EQ(got.status.size(), g_link.status_written());
  EXPECT_GE(g_link.status_written() + rig.loop().counters().telemetry_drops, 1001u);
}

TEST(LoopNoHeapDds, PlantedDdsCallOnTheLoopThreadIsCaught) {
  if (!kCountsMalloc)
    GTEST_SKIP() << "AddressSanitizer owns malloc: Cyclone's C allocations are not counted";
  std::string error;
  AllocationCounts c;
  {
    hal::dds::TelemetrySubscriber sub;
    NoHeapRegion region;
    sub.start(test_domain(), error);
    c = region.disarm();
  }
  EXPECT_GT(c.mallocs, 0);
}

}  // namespace
}  // namespace vigil::test
