// The SIL clock (sim_mujoco/sil/sim_hal.hpp): lockstep, computation takes
// no simulated time; paced, it takes compute_scale x its wall time, and the
// world is stepped to its last physics step not after the new time.
#include <gtest/gtest.h>

#include "sim_mujoco/sil/sim_hal.hpp"
#include "sim_rig.hpp"

namespace vigil::sim {
namespace {

// A wall clock the test moves by hand.
struct HandWall final : hal::Clock {
  hal::Micros t = 5000000;
  hal::Micros now_us() const override { return t; }
  void sleep_until_us(hal::Micros u) override { t = u > t ? u : t; }
};

TEST(PacedClock, ComputationTakesScaledSimulatedTime) {
  auto world = test::one_car_world(0, 0);
  SimDriver driver(*world, {});
  HandWall wall;
  LockstepClock clock(driver, &wall, 10.0);
  ASSERT_TRUE(clock.paced());
  clock.sleep_until_us(100000);
  EXPECT_EQ(clock.now_us(), 100000u);
  wall.t += 3000;  // 3 ms of computation on this machine: 30 ms on the ECU
  EXPECT_EQ(clock.now_us(), 130000u);
  EXPECT_EQ(driver.time_us(), 130000u) << "the world has moved on with the clock";
  wall.t += 1000;
  EXPECT_EQ(clock.now_us(), 140000u);
  // Sleeping to a time already past returns at once; computation counts from there.
  clock.sleep_until_us(120000);
  EXPECT_EQ(clock.now_us(), 140000u);
  wall.t += 500;
  EXPECT_EQ(clock.now_us(), 145000u);
  EXPECT_EQ(driver.time_us(), 144000u) << "the world at its last 2 ms step before";
}

TEST(PacedClock, ComputationBeforeTheFirstSleepCountsFromConstruction) {
  auto world = test::one_car_world(0, 0);
  SimDriver driver(*world, {});
  HandWall wall;  // 5 s on the wall clock already
  LockstepClock clock(driver, &wall, 10.0);
  EXPECT_EQ(clock.now_us(), 0u);
  wall.t += 2000;
  EXPECT_EQ(clock.now_us(), 20000u);
}

TEST(PacedClock, LockstepComputationTakesNoTime) {
  auto world = test::one_car_world(0, 0);
  SimDriver driver(*world, {});
  HandWall wall;
  LockstepClock clock(driver, &wall, 0.0);  // scale 0: lockstep
  EXPECT_FALSE(clock.paced());
  clock.sleep_until_us(100000);
  wall.t += 3000;
  EXPECT_EQ(clock.now_us(), 100000u);
}

}  // namespace
}  // namespace vigil::sim
