#pragma once
// The HAL over a MuJoCo world (architecture.md: the simulator stands behind
// the same HAL as the hardware). The simulator owns time: sleeping steps the
// physics, so a SIL run is faster than real time and repeats bit for bit.
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "hal/actuator.hpp"
#include "hal/clock.hpp"
#include "hal/vehicle_state.hpp"
#include "sim_mujoco/sil/behaviours.hpp"
#include "sim_mujoco/world/world.hpp"

namespace vigil::sim {

// What the sensors do to the truth: seeded noise, a fixed latency, random
// dropouts (an agent flagged invalid) and a window of NaN states.
struct SensorModel {
  std::uint64_t seed = 1;
  double position_noise_m = 0.0;
  double heading_noise_rad = 0.0;
  double speed_noise_m_s = 0.0;
  double latency_s = 0.0;     // at most kMaxLatencySteps physics steps
  double dropout_rate = 0.0;  // per read and agent
  double nan_from_s = -1.0;   // ego state NaN in [nan_from_s, nan_until_s)
  double nan_until_s = -1.0;
};

// The world, the other agents' controllers and the ego's low-level
// controller, advanced together one physics step at a time.
class SimDriver {
 public:
  SimDriver(World& world, std::vector<AgentController> controllers);
  void step();
  hal::Micros time_us() const { return steps_ * step_us_; }
  hal::Micros step_us() const { return step_us_; }
  World& world() { return world_; }
  const World& world() const { return world_; }

  // The ego's command from the loop: steering rate and jerk around the
  // planned steering angle and acceleration.
  void command(const hal::Command& c) {
    command_ = c;
    started_ = true;
  }
  const hal::Command& last_command() const { return command_; }

  // Agents in the game's order: cars first (ego = car 0), then pedestrians.
  int agents() const { return world_.cars() + world_.pedestrians(); }
  void truth(int agent, double out[6], int& dim) const;
  // Called after every physics step (sensor latency buffer, metrics).
  // Registered before the run; calling them allocates nothing.
  void add_observer(std::function<void()> f) { observers_.push_back(std::move(f)); }

 private:
  World& world_;
  std::vector<AgentController> controllers_;
  std::vector<std::function<void()>> observers_;
  hal::Command command_{};
  double speed_target_m_s_ = 0;
  bool started_ = false;
  std::uint64_t steps_ = 0;
  hal::Micros step_us_;
};

// Lockstep: sleeping steps the physics, and the loop's computation takes no
// simulated time, so a run repeats bit for bit and no solve misses its
// deadline. Paced (a wall clock and compute_scale > 0): computation takes
// simulated time too. Between sleeps, now_us() is the time of the last
// wake-up plus compute_scale x the wall time since, and the world is
// stepped to its last physics step not after it: the other agents move on while the loop
// computes, deadlines fall, and command ticks served during a solve are
// applied when they are served. compute_scale 1 is this machine in real
// time, larger a slower ECU. The wall time spent stepping the world is not
// counted as computation. Not repeatable: it follows the machine's speed.
class LockstepClock final : public hal::Clock {
 public:
  explicit LockstepClock(SimDriver& driver, const hal::Clock* wall = nullptr,
                         double compute_scale = 0)
      : driver_(driver), wall_(compute_scale > 0 ? wall : nullptr), scale_(compute_scale) {
    // Computation before the first sleep (INIT) counts from here.
    if (wall_ != nullptr) {
      woke_sim_us_ = driver_.time_us();
      woke_wall_us_ = wall_->now_us();
    }
  }
  hal::Micros now_us() const override { return wall_ != nullptr ? catch_up() : driver_.time_us(); }
  void sleep_until_us(hal::Micros t_us) override {
    while (driver_.time_us() < t_us) driver_.step();
    if (wall_ != nullptr) {
      woke_sim_us_ = driver_.time_us();
      woke_wall_us_ = wall_->now_us();
    }
  }
  bool paced() const { return wall_ != nullptr; }

 private:
  // The time to the microsecond; the world at its last physics step not after it.
  hal::Micros catch_up() const {
    const hal::Micros start = wall_->now_us();
    const hal::Micros due =
        woke_sim_us_ + hal::Micros(scale_ * double(start - woke_wall_us_) + 0.5);
    if (driver_.time_us() + driver_.step_us() > due) return std::max(due, driver_.time_us());
    while (driver_.time_us() + driver_.step_us() <= due) driver_.step();
    woke_wall_us_ += wall_->now_us() - start;
    return due;
  }

  SimDriver& driver_;
  const hal::Clock* wall_;
  double scale_;
  mutable hal::Micros woke_sim_us_ = 0, woke_wall_us_ = 0;
};

class SimStates final : public hal::VehicleStateSource {
 public:
  static constexpr int kMaxLatencySteps = 128;
  SimStates(SimDriver& driver, const SensorModel& sensors);
  bool read(hal::VehicleStates& out) override;
  // After every physics step (registered by the constructor).
  void record();
  unsigned dropouts() const { return dropouts_; }
  unsigned nan_reads() const { return nan_reads_; }

 private:
  SimDriver& driver_;
  SensorModel sensors_;
  std::mt19937_64 rng_;
  std::array<hal::VehicleStates, kMaxLatencySteps> history_{};
  std::uint64_t recorded_ = 0;
  int latency_steps_ = 0;
  unsigned dropouts_ = 0, nan_reads_ = 0;
};

class SimActuator final : public hal::ActuatorSink {
 public:
  explicit SimActuator(SimDriver& driver) : driver_(driver) {}
  void write(const hal::Command& c) override { driver_.command(c); }

 private:
  SimDriver& driver_;
};

}  // namespace vigil::sim
