// 1,000 cycles of the planner loop (solves, command ticks, telemetry,
// watchdog) allocate nothing after INIT (architecture.md). Every allocation
// entry point of this executable counts (tests/support); a planted
// allocation shows the hook sees what the loop would do.
#include "support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "loop_rig.hpp"

namespace vigil::test {
namespace {

using Rig = LoopRig<>;

// A telemetry sink that, when told, does what a naive DDS writer would.
class AllocatingTelemetry final : public hal::TelemetrySink {
 public:
  bool publish(const hal::StatusFrame& f) override {
    if (allocate) {
      std::vector<hal::StatusFrame> copy(1, f);
      g_sink = copy.data();
    }
    return true;
  }
  bool publish(const hal::EventFrame&) override { return true; }
  bool allocate = false;
};

TEST(LoopNoHeap, ThousandCyclesAfterInitAllocateNothing) {
  Rig rig;
  ASSERT_EQ(rig.start(planner::scenario::oncoming<double, 150>(0)), Rig::Loop::InitError::none);
  rig.cycles(1);  // INIT
  ASSERT_EQ(rig.loop().mode(), hal::Mode::ready);
  AllocationCounts c;
  {
    NoHeapRegion region;
    rig.cycles(1000);
    c = region.disarm();
  }
  EXPECT_EQ(c.total(), 0) << "news " << c.news << " mallocs " << c.mallocs;
  EXPECT_EQ(rig.loop().counters().cycles, 1001u);
  EXPECT_EQ(rig.loop().counters().solves, 1000u);
  EXPECT_EQ(rig.loop().counters().command_ticks, 10000u);
  EXPECT_EQ(rig.loop().mode(), hal::Mode::active);
}

TEST(LoopNoHeap, PlantedAllocationInTheLoopIsCaught) {
  Rig rig;
  AllocatingTelemetry telemetry;
  firmware::Hal hal{rig.clock, rig.states, rig.actuator, telemetry, rig.watchdog};
  rig.plant.reset(planner::scenario::oncoming<double, 150>(0), rig.clock);
  ASSERT_EQ(rig.loop().init(hal, planner::scenario::oncoming<double, 150>(0), {}),
            Rig::Loop::InitError::none);
  rig.cycles(1);
  telemetry.allocate = true;
  AllocationCounts c;
  {
    NoHeapRegion region;
    rig.cycles(3);
    c = region.disarm();
  }
  EXPECT_EQ(c.news, 3);  // one vector per status frame
}

}  // namespace
}  // namespace vigil::test
