#pragma once
// The planner loop on the fake HAL against the kinematic plant (lockstep on
// command stamps), with a sensor stage that can corrupt what the loop reads.
#include <algorithm>
#include <cmath>

#include "firmware/planner_loop.hpp"
#include "firmware/plant/kinematic_plant.hpp"
#include "hal/fake/fake_clock.hpp"
#include "hal/fake/ring_telemetry.hpp"
#include "hal/software_watchdog.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"

namespace vigil::test {

using OncomingSpec = planner::scenario::OncomingSpec<double, 150>;

enum class Fault {
  none,
  nan_ego,
  stale,
  missing_agent,
  not_valid,
  wrong_dim,
  out_of_range,
  read_fails
};

// Passes the plant's measurements through, corrupted as the test says.
class FaultyStates final : public hal::VehicleStateSource {
 public:
  FaultyStates(hal::VehicleStateSource& inner, const hal::Clock& clock)
      : inner_(inner), clock_(clock) {}
  bool read(hal::VehicleStates& out) override {
    if (fault == Fault::read_fails) return false;
    if (!inner_.read(out)) return false;
    hal::AgentState& ego = out.agent[0];
    switch (fault) {
      case Fault::nan_ego:
        ego.x[1] = std::numeric_limits<double>::quiet_NaN();
        break;
      case Fault::stale:
        ego.stamp_us -= 1000000;
        break;
      case Fault::missing_agent:
        out.count = 1;
        break;
      case Fault::not_valid:
        out.agent[1].valid = false;
        break;
      case Fault::wrong_dim:
        out.agent[1].dim = 4;
        break;
      case Fault::out_of_range:
        ego.x[3] = 100.0;
        break;
      case Fault::none:
      case Fault::read_fails:
        break;
    }
    return true;
  }
  Fault fault = Fault::none;

 private:
  hal::VehicleStateSource& inner_;
  const hal::Clock& clock_;
};

// Records every command and forwards it to the plant.
class TeeActuator final : public hal::ActuatorSink {
 public:
  explicit TeeActuator(hal::ActuatorSink& inner) : inner_(inner) {}
  void write(const hal::Command& c) override {
    if (c.safe_stop) ++safe_stop_count;
    if (std::fabs(c.jerk_m_s3) > max_abs_jerk) max_abs_jerk = std::fabs(c.jerk_m_s3);
    if (c.safe_stop && last.safe_stop)
      max_stop_accel_step =
          std::max(max_stop_accel_step, std::fabs(c.accel_m_s2 - last.accel_m_s2));
    if (c.safe_stop) min_stop_accel = std::min(min_stop_accel, c.accel_m_s2);
    last = c;
    ++count;
    hal::Command applied = c;
    if (bias_ticks > 0) {
      applied.jerk_m_s3 += jerk_bias_m_s3;
      --bias_ticks;
    }
    inner_.write(applied);
  }
  hal::Command last{};
  unsigned count = 0, safe_stop_count = 0;
  double max_abs_jerk = 0;
  // Between consecutive SAFE_STOP commands, and their lowest acceleration
  // (m/s^2): what a controller tracking accel_m_s2 would brake with.
  double max_stop_accel_step = 0, min_stop_accel = 0;
  // An actuator that adds jerk_bias_m_s3 to the next bias_ticks commands it
  // passes on, unseen by the loop: a slope or a brake that bites late.
  double jerk_bias_m_s3 = 0;
  int bias_ticks = 0;

 private:
  hal::ActuatorSink& inner_;
};

template <typename Spec = OncomingSpec>
struct LoopRig {
  using Loop = firmware::PlannerLoop<Spec>;
  hal::fake::FakeClock clock;
  firmware::KinematicPlant<Spec> plant;
  FaultyStates states{plant, clock};
  TeeActuator actuator{plant};
  hal::fake::RingTelemetry<256> telemetry;
  hal::SoftwareWatchdog watchdog{clock, 200000};
  firmware::Hal hal{clock, states, actuator, telemetry, watchdog};

  // One loop object per process: it holds the solver workspace (hundreds
  // of KiB), so it lives in static storage as on a target.
  static Loop& loop() {
    static Loop instance;
    return instance;
  }

  // The clock starts at 10 s so that "one second ago" exists.
  LoopRig() { clock.advance_us(10000000); }

  typename Loop::InitError start(const Spec& spec, const firmware::LoopConfig& cfg = {}) {
    plant.reset(spec, clock);
    return loop().init(hal, spec, cfg);
  }
  void cycles(int n) {
    for (int c = 0; c < n; ++c) loop().run_cycle();
  }
  int events_of(hal::EventCode code) const {
    int n = 0;
    for (int i = 0; i < telemetry.events.size(); ++i)
      if (telemetry.events.newest(i).code == code) ++n;
    return n;
  }
};

}  // namespace vigil::test
