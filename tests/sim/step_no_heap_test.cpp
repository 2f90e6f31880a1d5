// After build, 10,000 steps with commands and state reads every step make
// no heap call: MuJoCo works in mjData's own arena, and World keeps its
// per-car records in arrays sized at build. Every allocation entry point of
// this executable counts (tests/support).
#include "support/counting_allocator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_mujoco/world/oncoming_world.hpp"
#include "sim_rig.hpp"

namespace vigil::test {
namespace {

std::unique_ptr<sim::World> oncoming_with_pedestrian() {
  sim::WorldSpec spec = sim::oncoming_world_spec();
  spec.pedestrians = {{"walker", {-6, 2, kPi / 2, 1.4}}};
  std::string error;
  auto w = sim::World::build(spec, VIGIL_SIM_MODELS_DIR, error);
  EXPECT_TRUE(w) << error;
  return w;
}

void step_and_read(sim::World& w, int k) {
  const double t = k * 0.002;
  w.set_car_targets(0, 0.2 * std::sin(t), 3.1);
  w.set_car_targets(1, -0.1 * std::sin(t), 3.1);
  w.set_pedestrian_command(0, 0.1, 1.4);
  w.step();
  double car[6], ped[4];
  w.car_state(0, car);
  w.car_state(1, car);
  w.pedestrian_state(0, ped);
}

TEST(StepNoHeap, TenThousandStepsAfterBuildAllocateNothing) {
  auto w = oncoming_with_pedestrian();
  ASSERT_TRUE(w);
  AllocationCounts c;
  {
    NoHeapRegion region;
    for (int k = 0; k < 10000; ++k) step_and_read(*w, k);
    w->reset();
    c = region.disarm();
  }
  EXPECT_EQ(c.total(), 0) << "news " << c.news << " mallocs " << c.mallocs;
  EXPECT_GT(w->model()->nv, 0);
}

// The hooks see heap use in this executable (so the test above can fail).
TEST(StepNoHeap, HooksSeeAnAllocation) {
  AllocationCounts c;
  {
    NoHeapRegion region;
    std::vector<double> v(100);
    g_sink = v.data();
    c = region.disarm();
  }
  EXPECT_GT(c.news + c.mallocs, 0);
}

}  // namespace
}  // namespace vigil::test
