#pragma once
// What the sim tests share: one-car worlds and running a world for a while.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "sim_mujoco/world/world.hpp"

namespace vigil::test {

inline constexpr double kPi = 3.14159265358979323846;

// One car at the origin heading theta_rad, rolling at v0_m_s, steering 0.
inline std::unique_ptr<sim::World> one_car_world(double theta_rad, double v0_m_s) {
  sim::WorldSpec spec;
  spec.cars = {{"car", {0, 0, theta_rad, v0_m_s, 0, 0}}};
  std::string error;
  auto world = sim::World::build(spec, VIGIL_SIM_MODELS_DIR, error);
  EXPECT_TRUE(world) << error;
  return world;
}

inline int steps_in(const sim::World& w, double seconds) {
  return static_cast<int>(std::lround(seconds / w.model()->opt.timestep));
}

inline void run_for(sim::World& w, double seconds) {
  for (int k = steps_in(w, seconds); k > 0; --k) w.step();
}

}  // namespace vigil::test
