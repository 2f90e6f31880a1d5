// reset() returns to the initial state, and the same commands afterwards
// give a bit-identical run (the SIL's reruns and any regression depend on
// it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "sim_mujoco/world/oncoming_world.hpp"
#include "sim_rig.hpp"

namespace vigil::test {
namespace {

// 4 s of both cars weaving and changing speed, the pedestrian turning.
void drive(sim::World& w) {
  for (int k = 0; k < 2000; ++k) {
    const double t = k * w.model()->opt.timestep;
    w.set_car_targets(0, 0.3 * std::sin(2 * t), 3 + 2 * std::sin(t));
    w.set_car_targets(1, -0.2 * std::sin(3 * t), 4);
    w.set_pedestrian_command(0, 0.5 * std::cos(t), 1.2);
    w.step();
  }
}

struct Snapshot {
  std::vector<mjtNum> qpos, qvel, mocap_pos;
  double time_s;
  explicit Snapshot(const sim::World& w)
      : qpos(w.data()->qpos, w.data()->qpos + w.model()->nq),
        qvel(w.data()->qvel, w.data()->qvel + w.model()->nv),
        mocap_pos(w.data()->mocap_pos, w.data()->mocap_pos + 3 * w.model()->nmocap),
        time_s(w.time_s()) {}
};

bool bit_identical(const std::vector<mjtNum>& a, const std::vector<mjtNum>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(mjtNum) * a.size()) == 0;
}

TEST(ResetRepeats, SameCommandsAfterResetGiveBitIdenticalState) {
  sim::WorldSpec spec = sim::oncoming_world_spec();
  spec.pedestrians = {{"walker", {-6, 2, kPi / 2, 1.4}}};
  std::string error;
  auto w = sim::World::build(spec, VIGIL_SIM_MODELS_DIR, error);
  ASSERT_TRUE(w) << error;
  const Snapshot initial(*w);
  drive(*w);
  const Snapshot first(*w);
  ASSERT_FALSE(bit_identical(first.qpos, initial.qpos)) << "the run must move something";

  w->reset();
  const Snapshot after_reset(*w);
  EXPECT_TRUE(bit_identical(after_reset.qpos, initial.qpos));
  EXPECT_TRUE(bit_identical(after_reset.qvel, initial.qvel));
  EXPECT_TRUE(bit_identical(after_reset.mocap_pos, initial.mocap_pos));
  EXPECT_EQ(after_reset.time_s, 0);
  for (int i = 0; i < w->cars(); ++i) {  // the spec's state, rolling at v0
    double x[6];
    w->car_state(i, x);
    for (int k = 0; k < 5; ++k)
      EXPECT_NEAR(x[k], spec.cars[i].x0[k], 1e-9) << "car " << i << " x" << k;
    EXPECT_EQ(x[5], 0) << "acceleration restarts with the run";
  }
  double p[4];
  w->pedestrian_state(0, p);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(p[k], spec.pedestrians[0].x0[k]);

  drive(*w);
  const Snapshot second(*w);
  EXPECT_TRUE(bit_identical(second.qpos, first.qpos));
  EXPECT_TRUE(bit_identical(second.qvel, first.qvel));
  EXPECT_TRUE(bit_identical(second.mocap_pos, first.mocap_pos));
  EXPECT_EQ(second.time_s, first.time_s);
}

}  // namespace
}  // namespace vigil::test
