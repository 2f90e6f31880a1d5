// Running a World: stepping, resetting, and reading and commanding cars and
// pedestrians in the planner's conventions. Nothing here allocates.
#include "sim_mujoco/world/world.hpp"

#include <cmath>
#include <cstring>

#include "sim_mujoco/world/ackermann.hpp"
#include "sim_mujoco/world/heading.hpp"

namespace vigil::sim {

World::~World() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

double World::time_s() const { return d_->time; }
int World::cars() const { return static_cast<int>(cars_.size()); }
int World::pedestrians() const { return static_cast<int>(peds_.size()); }
const std::string& World::car_name(int i) const { return cars_[i].name; }
const std::string& World::pedestrian_name(int i) const { return peds_[i].name; }
double World::steer_limit_rad(int i) const { return cars_[i].steer_limit_rad; }
double World::wheelbase_m(int i) const { return cars_[i].wheelbase_m; }
double World::drive_lag_s(int i) const { return cars_[i].drive_lag_s; }

bool World::cars_touch(int i, int j) const {
  const int a = cars_[i].body, b = cars_[j].body;
  for (int k = 0; k < d_->ncon; ++k) {
    const int r1 = m_->body_rootid[m_->geom_bodyid[d_->contact[k].geom1]];
    const int r2 = m_->body_rootid[m_->geom_bodyid[d_->contact[k].geom2]];
    if ((r1 == a && r2 == b) || (r1 == b && r2 == a)) return true;
  }
  return false;
}
const mjModel* World::model() const { return m_; }
const mjData* World::data() const { return d_; }

// From qpos/qvel, not xmat: after mj_step the kinematics (xpos, xmat) still
// describe the state before the step, qpos and qvel the state after it.
// The free joint's linear velocity is in world axes; project it on the
// chassis +x axis, the first column of the rotation of quaternion q.
double World::forward_speed_m_s(int i) const {
  const Car& c = cars_[i];
  const mjtNum* q = d_->qpos + c.root_qpos + 3;
  const mjtNum* v = d_->qvel + c.root_qvel;
  const double fx = 1 - 2 * (q[2] * q[2] + q[3] * q[3]);
  const double fy = 2 * (q[1] * q[2] + q[0] * q[3]);
  const double fz = 2 * (q[1] * q[3] - q[0] * q[2]);
  return v[0] * fx + v[1] * fy + v[2] * fz;
}

// The pose's heading, unwrapped to within pi of the last step's, so a car
// heading south (theta = pi) does not flicker between +pi and -pi.
double World::heading_rad(int i) const {
  const Car& c = cars_[i];
  const double raw = theta_from_yaw_rad(yaw_of_quat_rad(d_->qpos + c.root_qpos + 3));
  return c.theta_rad + wrap_pi_rad(raw - c.theta_rad);
}

void World::step() {
  const double dt_s = m_->opt.timestep;
  mj_step(m_, d_);
  for (int i = 0; i < cars(); ++i) {
    Car& c = cars_[i];
    const double v = forward_speed_m_s(i);
    c.accel_m_s2 = (v - c.speed_m_s) / dt_s;
    c.speed_m_s = v;
    c.theta_rad = heading_rad(i);
  }
  for (Pedestrian& p : peds_) {
    // theta first, then position along the new heading (semi-implicit).
    p.x[2] += p.heading_rate_rad_s * dt_s;
    p.x[0] += p.x[3] * std::sin(p.x[2]) * dt_s;
    p.x[1] += p.x[3] * std::cos(p.x[2]) * dt_s;
    d_->mocap_pos[3 * p.mocap] = p.x[0];
    d_->mocap_pos[3 * p.mocap + 1] = p.x[1];
    quat_of_yaw(yaw_from_theta_rad(p.x[2]), d_->mocap_quat + 4 * p.mocap);
  }
}

void World::reset() {
  // (An empty vector's data() may be null, which memcpy must not see.)
  auto restore = [](mjtNum* to, const std::vector<mjtNum>& from) {
    if (!from.empty()) std::memcpy(to, from.data(), sizeof(mjtNum) * from.size());
  };
  mj_resetData(m_, d_);
  restore(d_->qpos, qpos0_);
  restore(d_->qvel, qvel0_);
  restore(d_->ctrl, ctrl0_);
  restore(d_->mocap_pos, mocap_pos0_);
  restore(d_->mocap_quat, mocap_quat0_);
  for (int i = 0; i < cars(); ++i) {
    cars_[i].theta_rad = cars_[i].theta0_rad;
    cars_[i].accel_m_s2 = 0;
    cars_[i].speed_m_s = forward_speed_m_s(i);
  }
  for (Pedestrian& p : peds_) {
    std::memcpy(p.x, p.x0, sizeof p.x);
    p.heading_rate_rad_s = 0;
  }
  // Kinematics and sensors consistent with the restored state.
  mj_forward(m_, d_);
}

void World::car_state(int i, double out[6]) const {
  const Car& c = cars_[i];
  out[0] = d_->qpos[c.root_qpos];
  out[1] = d_->qpos[c.root_qpos + 1];
  out[2] = heading_rad(i);
  out[3] = forward_speed_m_s(i);
  out[4] = bicycle_angle_rad(d_->qpos[c.steer_qpos[0]], d_->qpos[c.steer_qpos[1]], c.wheelbase_m,
                             c.half_track_m);
  out[5] = c.accel_m_s2;
}

void World::pedestrian_state(int i, double out[4]) const {
  std::memcpy(out, peds_[i].x, sizeof peds_[i].x);
}

void World::set_car_targets(int i, double steer_rad, double speed_m_s) {
  const Car& c = cars_[i];
  const double phi_rad = std::fmax(-c.steer_limit_rad, std::fmin(c.steer_limit_rad, steer_rad));
  ackermann_knuckles_rad(phi_rad, c.wheelbase_m, c.half_track_m, d_->ctrl[c.steer_act[0]],
                         d_->ctrl[c.steer_act[1]]);
  for (int k = 0; k < 2; ++k) d_->ctrl[c.drive_act[k]] = speed_m_s;
}

void World::set_pedestrian_command(int i, double heading_rate_rad_s, double speed_m_s) {
  peds_[i].heading_rate_rad_s = heading_rate_rad_s;
  peds_[i].x[3] = speed_m_s;
}

}  // namespace vigil::sim
