#include "sim_mujoco/sil/sim_hal.hpp"

#include <cmath>
#include <limits>

namespace vigil::sim {

SimDriver::SimDriver(World& world, std::vector<AgentController> controllers)
    : world_(world),
      controllers_(std::move(controllers)),
      step_us_(hal::Micros(std::llround(world.model()->opt.timestep * 1e6))) {
  double ego[6];
  world_.car_state(0, ego);
  speed_target_m_s_ = ego[3];
}

void SimDriver::truth(int agent, double out[6], int& dim) const {
  if (agent < world_.cars()) {
    world_.car_state(agent, out);
    dim = 6;
  } else {
    world_.pedestrian_state(agent - world_.cars(), out);
    dim = 4;
  }
}

void SimDriver::step() {
  const double t_s = double(time_us()) * 1e-6;
  const double dt_s = double(step_us_) * 1e-6;
  double ego[6];
  world_.car_state(0, ego);
  for (int a = 1; a < agents(); ++a) {
    double x[6] = {0, 0, 0, 0, 0, 0};
    int dim = 0;
    truth(a, x, dim);
    AgentView view{x[0], x[1], x[2], x[3], dim == 6 ? x[4] : 0.0, dim == 6};
    if (view.is_car) {
      view.wheelbase_m = world_.wheelbase_m(a);
      view.max_steer_rad = world_.steer_limit_rad(a);
    }
    const AgentTargets t = controllers_[std::size_t(a - 1)].targets(t_s, view, ego[0], ego[1]);
    if (view.is_car)
      world_.set_car_targets(a, t.steer_or_rate, t.speed_m_s);
    else
      world_.set_pedestrian_command(a - world_.cars(), t.steer_or_rate, t.speed_m_s);
  }
  // The ego's low-level controller: steering along the commanded rate from
  // the planned angle; speed from integrating the commanded acceleration,
  // pulled toward the measured speed so it cannot wind up, and led by
  // acceleration x the speed servo's lag: without the lead the servo's
  // error is what the pull leaves (0.3 m/s), and a 3 m/s^2 stop in lane
  // brakes at 0.6 m/s^2.
  if (started_) {
    const double since_s = t_s - double(command_.stamp_us) * 1e-6;
    const double steer = command_.steer_rad + command_.steer_rate_rad_s * since_s;
    const double accel = command_.accel_m_s2 + command_.jerk_m_s3 * since_s;
    speed_target_m_s_ += accel * dt_s + 0.02 * (ego[3] - speed_target_m_s_);
    const double lead = speed_target_m_s_ + accel * world_.drive_lag_s(0);
    world_.set_car_targets(0, steer, lead < 0 ? 0 : lead);
  } else {
    world_.set_car_targets(0, 0.0, speed_target_m_s_);  // before engagement: hold speed
  }
  world_.step();
  ++steps_;
  for (const auto& f : observers_) f();
}

SimStates::SimStates(SimDriver& driver, const SensorModel& sensors)
    : driver_(driver), sensors_(sensors), rng_(sensors.seed) {
  const double step_s = driver.world().model()->opt.timestep;
  latency_steps_ = int(std::lround(sensors.latency_s / step_s));
  if (latency_steps_ >= kMaxLatencySteps) latency_steps_ = kMaxLatencySteps - 1;
  if (latency_steps_ < 0) latency_steps_ = 0;
  record();
  driver.add_observer([this] { record(); });
}

void SimStates::record() {
  hal::VehicleStates& s = history_[recorded_ % kMaxLatencySteps];
  s.count = std::uint8_t(driver_.agents());
  for (int a = 0; a < s.count && a < hal::kMaxAgents; ++a) {
    hal::AgentState& st = s.agent[std::size_t(a)];
    double x[6] = {0, 0, 0, 0, 0, 0};
    int dim = 0;
    driver_.truth(a, x, dim);
    st.dim = std::uint8_t(dim);
    st.valid = true;
    st.stamp_us = driver_.time_us();
    for (int i = 0; i < dim; ++i) st.x[std::size_t(i)] = x[i];
  }
  ++recorded_;
}

bool SimStates::read(hal::VehicleStates& out) {
  const std::uint64_t newest = recorded_ - 1;
  const std::uint64_t index = newest >= std::uint64_t(latency_steps_) ? newest - latency_steps_ : 0;
  out = history_[index % kMaxLatencySteps];
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int a = 0; a < out.count; ++a) {
    hal::AgentState& st = out.agent[std::size_t(a)];
    st.x[0] += sensors_.position_noise_m * unit(rng_);
    st.x[1] += sensors_.position_noise_m * unit(rng_);
    st.x[2] += sensors_.heading_noise_rad * unit(rng_);
    st.x[3] += sensors_.speed_noise_m_s * unit(rng_);
    if (sensors_.dropout_rate > 0 && uniform(rng_) < sensors_.dropout_rate) {
      st.valid = false;
      ++dropouts_;
    }
  }
  const double t_s = double(driver_.time_us()) * 1e-6;
  if (t_s >= sensors_.nan_from_s && t_s < sensors_.nan_until_s) {
    out.agent[0].x[1] = std::numeric_limits<double>::quiet_NaN();
    ++nan_reads_;
  }
  return true;
}

}  // namespace vigil::sim
