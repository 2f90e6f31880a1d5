// One physics step of the oncoming world (2 cars on the road with its lane
// markings), both cars driving and weaving. What makes a MuJoCo step slow
// is a runaway contact count or a constraint solver that stops converging,
// so those are asserted, step by step; the wall time per step is printed
// for the reader ("mean_step_us"), not asserted, since it is the machine's
// as much as the model's.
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

TEST(StepWork, OncomingWorldKeepsItsContactsAndSolverConverges) {
  std::string error;
  auto w = sim::World::build(sim::oncoming_world_spec(), VIGIL_SIM_MODELS_DIR, error);
  ASSERT_TRUE(w) << error;
  const mjModel* m = w->model();
  const mjData* d = w->data();
  // Tyres are spheres that touch only the road plane: one contact each.
  const int tyre_contacts = 4 * w->cars();
  constexpr int kSteps = 10000;
  std::vector<double> step_us(kSteps);
  int ncon_min = tyre_contacts, ncon_max = 0, solver_iter_max = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * 0.002;
    w->set_car_targets(0, 0.2 * std::sin(t), 3.1);
    w->set_car_targets(1, -0.2 * std::sin(t), 3.1);
    const auto start = std::chrono::steady_clock::now();
    w->step();
    step_us[k] =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    // The first steps settle the cars onto the road from their spawn pose.
    if (k < 100) continue;
    ncon_min = std::min(ncon_min, d->ncon);
    ncon_max = std::max(ncon_max, d->ncon);
    solver_iter_max = std::max(solver_iter_max, d->solver_iter);
  }
  double mean_us = 0;
  for (double us : step_us) mean_us += us / kSteps;
  std::sort(step_us.begin(), step_us.end());
  std::printf(
      "oncoming world: mean_step_us %.1f p99_step_us %.1f max_step_us %.1f (nv %d); "
      "contacts %d..%d, solver iterations at most %d of %d\n",
      mean_us, step_us[kSteps * 99 / 100], step_us.back(), m->nv, ncon_min, ncon_max,
      solver_iter_max, m->opt.iterations);
  RecordProperty("mean_step_us", std::to_string(mean_us));
  EXPECT_EQ(ncon_min, tyre_contacts) << "a tyre left the road";
  EXPECT_EQ(ncon_max, tyre_contacts) << "something besides the tyres touches";
  EXPECT_LT(solver_iter_max, m->opt.iterations) << "the constraint solver ran out of iterations";
  EXPECT_GT(solver_iter_max, 0);
}

}  // namespace
}  // namespace vigil::test
