// Building a World: composing or reading the MJCF, loading it, finding the
// cars and pedestrians in the compiled model by name, and placing them.
#include <cmath>
#include <cstring>
#include <filesystem>

#include "sim_mujoco/world/ackermann.hpp"
#include "sim_mujoco/world/heading.hpp"
#include "sim_mujoco/world/mjcf_compose.hpp"
#include "sim_mujoco/world/world.hpp"

namespace vigil::sim {
namespace {

constexpr const char* kVfsName = "vigil_world.xml";
constexpr const char* kChassisSuffix = "chassis";
constexpr const char* kPedestrianSuffix = "pedestrian";

std::string trimmed(const char* s) {
  std::string out(s);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// MuJoCo's loader reads a file by name; the VFS makes our string one.
// mjVFS is ~2 MB (platform-notes.md): on the heap, freed on return.
mjModel* load_from_memory(const std::string& xml, std::string& mujoco_error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVfsName, static_cast<int>(xml.size())) != 0) {
    mujoco_error = "could not make the in-memory file";
    return nullptr;
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kVfsName)], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(kVfsName, vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  mujoco_error = trimmed(err);
  return m;
}

}  // namespace

std::unique_ptr<World> World::build(const WorldSpec& spec, const std::string& models_dir,
                                    std::string& error) {
  ComposedMjcf mjcf;
  if (!compose_mjcf(spec, models_dir, mjcf, error)) return nullptr;
  std::string mujoco_error;
  mjModel* m = load_from_memory(mjcf.text, mujoco_error);
  if (!m) {
    const std::string where = locate_mujoco_error(mjcf, mujoco_error);
    error = "MuJoCo could not load the world composed from '" + models_dir + "'" +
            (where.empty()
                 ? ""
                 : " (at " + where + "; MuJoCo's own line numbers count the composed document)") +
            ": " + mujoco_error;
    return nullptr;
  }
  return adopt(m, &spec, error);
}

std::unique_ptr<World> World::load_file(const std::string& path, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    error = "model file '" + path + "' does not exist";
    return nullptr;
  }
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  if (!m) {
    error = "MuJoCo could not load '" + path + "': " + trimmed(err);
    return nullptr;
  }
  return adopt(m, nullptr, error);
}

std::unique_ptr<World> World::adopt(mjModel* m, const WorldSpec* spec, std::string& error) {
  std::unique_ptr<World> w(new World());
  w->m_ = m;
  w->d_ = mj_makeData(m);
  if (!w->find_bodies(error)) return nullptr;
  if (spec && !w->place(*spec, error)) return nullptr;
  w->snapshot_initial_state();
  w->reset();
  return w;
}

// Cars: bodies <name>_chassis on a free joint, with the joints, actuators
// and tyre car.xml names. Pedestrians: mocap bodies <name>_pedestrian.
bool World::find_bodies(std::string& error) {
  for (int b = 1; b < m_->nbody; ++b) {
    const char* raw = mj_id2name(m_, mjOBJ_BODY, b);
    const std::string body = raw ? raw : "";
    if (ends_with(body, std::string("_") + kChassisSuffix) && m_->body_jntnum[b] > 0 &&
        m_->jnt_type[m_->body_jntadr[b]] == mjJNT_FREE) {
      const std::string prefix = body.substr(0, body.size() - std::strlen(kChassisSuffix));
      Car c{};
      c.name = prefix.substr(0, prefix.size() - 1);
      bool ok = true;
      auto id = [&](mjtObj type, const char* kind, const char* suffix) {
        const int i = mj_name2id(m_, type, (prefix + suffix).c_str());
        if (i < 0 && ok) {
          error = "car '" + c.name + "': the model has no " + kind + " '" + prefix + suffix + "'";
          ok = false;
        }
        return i;
      };
      const int steer[2] = {id(mjOBJ_JOINT, "joint", "steer_fl"),
                            id(mjOBJ_JOINT, "joint", "steer_fr")};
      const int spin[4] = {id(mjOBJ_JOINT, "joint", "spin_fl"), id(mjOBJ_JOINT, "joint", "spin_fr"),
                           id(mjOBJ_JOINT, "joint", "spin_rl"),
                           id(mjOBJ_JOINT, "joint", "spin_rr")};
      c.steer_act[0] = id(mjOBJ_ACTUATOR, "actuator", "steer_fl");
      c.steer_act[1] = id(mjOBJ_ACTUATOR, "actuator", "steer_fr");
      c.drive_act[0] = id(mjOBJ_ACTUATOR, "actuator", "drive_rl");
      c.drive_act[1] = id(mjOBJ_ACTUATOR, "actuator", "drive_rr");
      const int tyre = id(mjOBJ_GEOM, "geom", "tyre_rl");
      if (!ok) return false;
      const int root = m_->body_jntadr[b];
      c.root_qpos = m_->jnt_qposadr[root];
      c.root_qvel = m_->jnt_dofadr[root];
      for (int k = 0; k < 2; ++k) c.steer_qpos[k] = m_->jnt_qposadr[steer[k]];
      for (int k = 0; k < 4; ++k) c.spin_qvel[k] = m_->jnt_dofadr[spin[k]];
      c.tyre_radius_m = m_->geom_size[3 * tyre];
      // Tread force per wheel is kv (target - r omega) (gear = r), so the
      // speed obeys M_eff v' = sum kv (target - v), M_eff counting the
      // wheels' spin inertia as I / r^2.
      double mass_kg = m_->body_subtreemass[b];
      for (int k = 0; k < 4; ++k)
        mass_kg +=
            m_->body_inertia[3 * m_->jnt_bodyid[spin[k]] + 1] / (c.tyre_radius_m * c.tyre_radius_m);
      const double kv = m_->actuator_gainprm[mjNGAIN * c.drive_act[0]] +
                        m_->actuator_gainprm[mjNGAIN * c.drive_act[1]];
      c.drive_lag_s = mass_kg / kv;
      c.body = b;
      // Knuckle positions in the chassis frame (the rear axle's midpoint).
      const int knuckle = m_->jnt_bodyid[steer[0]];
      c.wheelbase_m = m_->body_pos[3 * knuckle];
      c.half_track_m = m_->body_pos[3 * knuckle + 1];
      c.steer_limit_rad =
          bicycle_limit_rad(m_->jnt_range[2 * steer[0] + 1], c.wheelbase_m, c.half_track_m);
      cars_.push_back(c);
    } else if (ends_with(body, std::string("_") + kPedestrianSuffix) && m_->body_mocapid[b] >= 0) {
      Pedestrian p{};
      p.name = body.substr(0, body.size() - std::strlen(kPedestrianSuffix) - 1);
      p.mocap = m_->body_mocapid[b];
      peds_.push_back(p);
    }
  }
  return true;
}

// The spec's initial states: qpos for pose and steering, qvel for a car
// already rolling at v0 (wheels spinning to match), targets that hold both.
bool World::place(const WorldSpec& spec, std::string& error) {
  if (spec.cars.size() != cars_.size() || spec.pedestrians.size() != peds_.size()) {
    error = "the composed model has " + std::to_string(cars_.size()) + " cars and " +
            std::to_string(peds_.size()) + " pedestrians, the spec " +
            std::to_string(spec.cars.size()) + " and " + std::to_string(spec.pedestrians.size());
    return false;
  }
  mj_resetData(m_, d_);
  for (std::size_t i = 0; i < spec.cars.size(); ++i) {
    Car& c = cars_[i];
    const double* x0 = spec.cars[i].x0;
    if (std::abs(x0[4]) > c.steer_limit_rad) {
      error = "car '" + c.name + "': initial steering " + std::to_string(x0[4]) +
              " rad is beyond the car's limit +-" + std::to_string(c.steer_limit_rad) + " rad";
      return false;
    }
    const double yaw = yaw_from_theta_rad(x0[2]);
    mjtNum* q = d_->qpos + c.root_qpos;
    q[0] = x0[0];
    q[1] = x0[1];
    quat_of_yaw(yaw, q + 3);
    double knuckle_rad[2];
    ackermann_knuckles_rad(x0[4], c.wheelbase_m, c.half_track_m, knuckle_rad[0], knuckle_rad[1]);
    for (int k = 0; k < 2; ++k) d_->qpos[c.steer_qpos[k]] = knuckle_rad[k];
    mjtNum* v = d_->qvel + c.root_qvel;
    v[0] = x0[3] * std::cos(yaw);
    v[1] = x0[3] * std::sin(yaw);
    for (int k = 0; k < 4; ++k) d_->qvel[c.spin_qvel[k]] = x0[3] / c.tyre_radius_m;
    for (int k = 0; k < 2; ++k) {
      d_->ctrl[c.steer_act[k]] = knuckle_rad[k];
      d_->ctrl[c.drive_act[k]] = x0[3];
    }
    c.theta0_rad = x0[2];
  }
  for (std::size_t i = 0; i < spec.pedestrians.size(); ++i) {
    Pedestrian& p = peds_[i];
    std::memcpy(p.x0, spec.pedestrians[i].x0, sizeof p.x0);
    d_->mocap_pos[3 * p.mocap] = p.x0[0];
    d_->mocap_pos[3 * p.mocap + 1] = p.x0[1];
    quat_of_yaw(yaw_from_theta_rad(p.x0[2]), d_->mocap_quat + 4 * p.mocap);
  }
  return true;
}

// What reset() restores. Without place() (a file loaded as is) that is
// the model's own pose at rest.
void World::snapshot_initial_state() {
  qpos0_.assign(d_->qpos, d_->qpos + m_->nq);
  qvel0_.assign(d_->qvel, d_->qvel + m_->nv);
  ctrl0_.assign(d_->ctrl, d_->ctrl + m_->nu);
  mocap_pos0_.assign(d_->mocap_pos, d_->mocap_pos + 3 * m_->nmocap);
  mocap_quat0_.assign(d_->mocap_quat, d_->mocap_quat + 4 * m_->nmocap);
  for (Car& c : cars_) {
    const double raw = theta_from_yaw_rad(yaw_of_quat_rad(d_->qpos + c.root_qpos + 3));
    // A spec's theta (say 3 pi) stands; a file's is read off its pose.
    c.theta0_rad = c.theta0_rad + wrap_pi_rad(raw - c.theta0_rad);
  }
  for (Pedestrian& p : peds_) {
    const mjtNum* pos = d_->mocap_pos + 3 * p.mocap;
    const double raw = theta_from_yaw_rad(yaw_of_quat_rad(d_->mocap_quat + 4 * p.mocap));
    p.x0[0] = pos[0];
    p.x0[1] = pos[1];
    p.x0[2] = p.x0[2] + wrap_pi_rad(raw - p.x0[2]);
  }
}

}  // namespace vigil::sim
