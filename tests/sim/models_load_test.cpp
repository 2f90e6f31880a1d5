// Every shipped MJCF loads, the builder's worlds start where their specs
// say, and the car model has the planner's geometry (bicycle6.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/dynamics/bicycle6.hpp"
#include "sim_mujoco/world/mjcf_compose.hpp"
#include "sim_mujoco/world/oncoming_world.hpp"
#include "sim_rig.hpp"

namespace vigil::test {
namespace {

const std::string kModels = VIGIL_SIM_MODELS_DIR;

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

sim::WorldSpec two_cars_and_a_pedestrian() {
  sim::WorldSpec spec = sim::oncoming_world_spec();
  spec.pedestrians = {{"walker", {-6, 2, kPi / 2, 1.4}}};
  return spec;
}

TEST(ModelsLoad, OncomingFileLoadsAsIsWithItsTwoCarsAtRest) {
  std::string error;
  auto w = sim::World::load_file(kModels + "/oncoming.xml", error);
  ASSERT_TRUE(w) << error;
  ASSERT_EQ(w->cars(), 2);
  EXPECT_EQ(w->pedestrians(), 0);
  EXPECT_EQ(w->car_name(0), "ego");
  EXPECT_EQ(w->car_name(1), "oncoming");
  double x[6];
  w->car_state(0, x);
  EXPECT_NEAR(x[0], 1.5, 1e-9);
  EXPECT_NEAR(x[1], -15, 1e-9);
  EXPECT_NEAR(x[2], 0, 1e-9);
  EXPECT_EQ(x[3], 0);  // a file carries no velocities
  w->car_state(1, x);
  EXPECT_NEAR(x[0], -1.5, 1e-9);
  EXPECT_NEAR(std::abs(x[2]), kPi, 1e-9);  // southbound: theta = +-pi
  w->step();                               // and it simulates
  EXPECT_GT(w->time_s(), 0);
}

TEST(ModelsLoad, RoadLoadsOnItsOwn) {
  std::string error;
  auto w = sim::World::load_file(kModels + "/road.xml", error);
  ASSERT_TRUE(w) << error;
  EXPECT_EQ(w->cars(), 0);
}

// oncoming.xml is what the builder makes of oncoming_world_spec(), so the
// viewer shows the model the tests check. After editing a template, copy
// the printed file over it.
TEST(ModelsLoad, OncomingFileIsTheComposedOncomingWorld) {
  sim::ComposedMjcf mjcf;
  std::string error;
  ASSERT_TRUE(sim::compose_mjcf(sim::oncoming_world_spec(), kModels, mjcf, error)) << error;
  if (read_all(kModels + "/oncoming.xml") != mjcf.text) {
    const auto fresh = std::filesystem::temp_directory_path() / "oncoming.xml";
    std::ofstream(fresh, std::ios::binary) << mjcf.text;
    ADD_FAILURE() << "sim_mujoco/models/oncoming.xml is stale: cp " << fresh.string() << " "
                  << kModels << "/oncoming.xml";
  }
}

TEST(ModelsLoad, BuiltWorldStartsWhereTheSpecSays) {
  const sim::WorldSpec spec = two_cars_and_a_pedestrian();
  std::string error;
  auto w = sim::World::build(spec, kModels, error);
  ASSERT_TRUE(w) << error;
  ASSERT_EQ(w->cars(), 2);
  ASSERT_EQ(w->pedestrians(), 1);
  EXPECT_EQ(w->model()->nu, 8);      // 2 knuckle servos + 2 drives per car
  EXPECT_EQ(w->model()->nmocap, 1);  // the pedestrian
  for (int i = 0; i < 2; ++i) {
    double x[6];
    w->car_state(i, x);
    for (int k = 0; k < 5; ++k)
      EXPECT_NEAR(x[k], spec.cars[i].x0[k], 1e-9) << "car " << i << " x" << k;
    EXPECT_EQ(x[5], 0);  // no acceleration before the first step
  }
  double p[4];
  w->pedestrian_state(0, p);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(p[k], spec.pedestrians[0].x0[k]);
  const mjtNum* mocap = w->data()->mocap_pos;
  EXPECT_DOUBLE_EQ(mocap[0], -6);
  EXPECT_DOUBLE_EQ(mocap[1], 2);
}

TEST(ModelsLoad, SouthboundHeadingStaysContinuousAtPi) {
  std::string error;
  auto w = sim::World::build(sim::oncoming_world_spec(), kModels, error);
  ASSERT_TRUE(w) << error;
  w->set_car_targets(1, -0.01, 3.1);  // a slight left drift across theta = pi
  double x[6];
  for (int k = 0; k < 1000; ++k) {
    w->step();
    w->car_state(1, x);
    ASSERT_NEAR(x[2], kPi, 0.2) << "step " << k;
  }
}

TEST(ModelsLoad, CarHasThePlannersGeometry) {
  auto w = one_car_world(0, 0);
  ASSERT_TRUE(w);
  const mjModel* m = w->model();
  EXPECT_DOUBLE_EQ(w->wheelbase_m(0), planner::Bicycle6<double>{}.wheelbase_m);
  EXPECT_NEAR(w->steer_limit_rad(0), 0.6, 1e-4);  // scenarios.md: |phi| <= 0.6
  // The drives' gear is the tyre radius, so their target is in m/s.
  const int drive = mj_name2id(m, mjOBJ_ACTUATOR, "car_drive_rl");
  const int tyre = mj_name2id(m, mjOBJ_GEOM, "car_tyre_rl");
  ASSERT_GE(drive, 0);
  ASSERT_GE(tyre, 0);
  EXPECT_DOUBLE_EQ(m->actuator_gear[6 * drive], m->geom_size[3 * tyre]);
  // Chassis-wheel contacts excluded, all four.
  const int chassis = mj_name2id(m, mjOBJ_BODY, "car_chassis");
  int excluded = 0;
  for (int e = 0; e < m->nexclude; ++e) {
    // signature = (body1 + 1) << 16 + body2 + 1 (mjmodel.h)
    const int a = (m->exclude_signature[e] >> 16) - 1, b = (m->exclude_signature[e] & 0xFFFF) - 1;
    excluded += (a == chassis || b == chassis);
  }
  EXPECT_EQ(excluded, 4);
  EXPECT_NEAR(m->body_subtreemass[chassis], 1590, 1e-9);  // 1500 + 4 x 20 + 2 x 5
}

TEST(ModelsLoad, TimestepComesFromTheSpec) {
  sim::WorldSpec spec;
  spec.timestep_s = 0.001;
  std::string error;
  auto w = sim::World::build(spec, kModels, error);
  ASSERT_TRUE(w) << error;
  EXPECT_EQ(w->model()->opt.timestep, 0.001);
  EXPECT_EQ(w->model()->opt.cone, mjCONE_ELLIPTIC);  // road.xml's option merges, not resets
}

}  // namespace
}  // namespace vigil::test
