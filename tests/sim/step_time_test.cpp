// The cost of one physics step of the oncoming world (2 cars on the road
// with its lane markings), both cars driving and weaving: printed, and
// bounded loosely so a pathological model (a runaway contact count, a
// solver that stops converging) fails. Measured on the 2-core development
// machine: see the test's output ("mean_step_us").
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim_mujoco/world/oncoming_world.hpp"
#include "sim_rig.hpp"

namespace vigil::test {
namespace {

TEST(StepTime, OncomingWorldStepsInWellUnderAMillisecond) {
  std::string error;
  auto w = sim::World::build(sim::oncoming_world_spec(), VIGIL_SIM_MODELS_DIR, error);
  ASSERT_TRUE(w) << error;
  constexpr int kSteps = 10000;
  std::vector<double> step_us(kSteps);
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * 0.002;
    w->set_car_targets(0, 0.2 * std::sin(t), 3.1);
    w->set_car_targets(1, -0.2 * std::sin(t), 3.1);
    const auto start = std::chrono::steady_clock::now();
    w->step();
    step_us[k] =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  }
  double mean_us = 0;
  for (double us : step_us) mean_us += us / kSteps;
  std::sort(step_us.begin(), step_us.end());
  const double p99_us = step_us[kSteps * 99 / 100];
  std::printf("oncoming world: mean_step_us %.1f p99_step_us %.1f max_step_us %.1f (nv %d)\n",
              mean_us, p99_us, step_us.back(), w->model()->nv);
  RecordProperty("mean_step_us", std::to_string(mean_us));
  RecordProperty("p99_step_us", std::to_string(p99_us));
  // 500 Hz real time needs < 2000 us; a healthy step is ~25x below this.
  EXPECT_LT(mean_us, 500);
}

}  // namespace
}  // namespace vigil::test
