#pragma once
// A MuJoCo world of bicycle6 cars and unicycle4 pedestrians on a road,
// read and driven in the planner's conventions (world_spec.hpp). Owns the
// mjModel and mjData. After build() nothing here allocates: step() and the
// accessors only touch arrays sized at build time.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "sim_mujoco/world/world_spec.hpp"

namespace vigil::sim {

class World {
 public:
  // Composes the MJCF (mjcf_compose.hpp) from the templates in models_dir
  // and loads it from memory through MuJoCo's VFS. On failure: nullptr, and
  // `error` holds MuJoCo's message and the template file and line at fault.
  static std::unique_ptr<World> build(const WorldSpec& spec, const std::string& models_dir,
                                      std::string& error);
  // Loads a complete MJCF file as is (the viewer's oncoming.xml). Cars are
  // the bodies named <name>_chassis on a free joint, pedestrians the mocap
  // bodies named <name>_pedestrian; they start from the model's own pose,
  // at rest. Same error contract as build().
  static std::unique_ptr<World> load_file(const std::string& path, std::string& error);

  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

  double time_s() const;
  // One physics step of model()->opt.timestep; then pedestrians advance
  // kinematically (unicycle, semi-implicit Euler) by their command.
  void step();
  // Back to the initial state: mj_resetData plus the initial poses,
  // velocities and targets. The same commands afterwards give a
  // bit-identical run.
  void reset();

  int cars() const;
  int pedestrians() const;
  const std::string& car_name(int i) const;
  const std::string& pedestrian_name(int i) const;
  // Car i's largest bicycle steering angle (0.6 rad for car.xml) and
  // wheelbase (4.0 m), as the compiled model has them.
  double steer_limit_rad(int i) const;
  double wheelbase_m(int i) const;
  // Time constant (s) of car i's speed servo: a speed target held this far
  // ahead of the tread speed gives an acceleration of 1 m/s^2 per m/s.
  double drive_lag_s(int i) const;
  // Whether a geom of car i touches a geom of car j in the last step's
  // contacts: physical contact, body to body (tyres touch only the road).
  bool cars_touch(int i, int j) const;

  // bicycle6 state of car i (0 <= i < cars()): p = rear-axle midpoint,
  // theta continuous (unwrapped across steps, not folded to +-pi), v the
  // chassis' forward speed, phi the bicycle angle of the two knuckles
  // (ackermann.hpp; their mean to first order), a the forward acceleration
  // over the last step (finite difference of v; 0 after reset).
  void car_state(int i, double out[6]) const;
  // unicycle4 state of pedestrian i: (p_x, p_y, theta, v = commanded speed).
  void pedestrian_state(int i, double out[4]) const;

  // Targets for car i's inner loops: bicycle steering angle (rad, planner
  // sign, clipped to +-steer_limit_rad(i)), which becomes the two knuckle
  // servos' Ackermann angles, and tread speed (m/s) for both rear-wheel
  // velocity actuators.
  void set_car_targets(int i, double steer_rad, double speed_m_s);
  void set_pedestrian_command(int i, double heading_rate_rad_s, double speed_m_s);

  const mjModel* model() const;
  const mjData* data() const;

 private:
  // Where car i lives in mjModel/mjData, and what step() keeps for it.
  struct Car {
    std::string name;
    int root_qpos, root_qvel;        // free joint: position, quaternion / velocities
    int steer_qpos[2];               // knuckle hinges (fl, fr)
    int spin_qvel[4];                // wheel hinges (fl, fr, rl, rr)
    int steer_act[2], drive_act[2];  // actuators (fl, fr) and (rl, rr)
    double tyre_radius_m;
    double wheelbase_m, half_track_m;  // knuckle positions in the chassis frame
    double steer_limit_rad;            // bicycle angle at the inner knuckle's stop
    double drive_lag_s;                // speed servo: effective mass / the drives' kv
    int body;                          // the chassis (the root of every geom of the car)
    double theta0_rad, theta_rad;      // continuous heading: initial, last step
    double speed_m_s;                  // forward speed after the last step
    double accel_m_s2;                 // its change over the last step / dt
  };
  struct Pedestrian {
    std::string name;
    int mocap;
    double x0[4], x[4];  // unicycle4 state: initial, now
    double heading_rate_rad_s;
  };

  World() = default;
  static std::unique_ptr<World> adopt(mjModel* m, const WorldSpec* spec, std::string& error);
  bool find_bodies(std::string& error);
  bool place(const WorldSpec& spec, std::string& error);
  void snapshot_initial_state();
  double forward_speed_m_s(int i) const;
  double heading_rad(int i) const;

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<Car> cars_;
  std::vector<Pedestrian> peds_;
  // The initial state reset() restores (sizes nq, nv, nu, 3 nmocap, 4 nmocap).
  std::vector<mjtNum> qpos0_, qvel0_, ctrl0_, mocap_pos0_, mocap_quat0_;
};

}  // namespace vigil::sim
