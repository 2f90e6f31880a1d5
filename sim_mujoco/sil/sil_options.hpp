#pragma once
// vigil-sil's command line, checked: every bad value is a message.
#include <cstdint>
#include <string>
#include <vector>

#include "sim_mujoco/sil/behaviours.hpp"
#include "sim_mujoco/sil/sim_hal.hpp"

namespace vigil::sim {

struct SilOptions {
  std::string scenario = "oncoming";  // oncoming | intersection
  std::string scenario_file;          // a vigil.scenario/1 file instead of --scenario
  double t_adv_s = 2.5;
  bool t_adv_given = false;  // a scenario file's own t_adv_s holds unless --t-adv is given
  Behaviour behaviour = Behaviour::distracted;
  std::uint64_t seed = 1;
  double duration_s = 15.0;
  bool telemetry = false;
  long domain = -1;  // DDS domain of --telemetry; < 0: VIGIL_DDS_DOMAIN or CYCLONEDDS_URI's
  bool plots = true;
  bool quiet = false;
  // > 0: the loop's computation takes this many times its wall time in
  // simulated time (LockstepClock, paced); 0: lockstep, repeatable.
  double compute_scale = 0;
  std::string out_dir = "build/sil";
  std::string replay_file;
  std::string models_dir;  // default: the source tree's sim_mujoco/models
  SensorModel sensors;

  bool campaign = false;
  std::vector<double> campaign_t_adv = {0, 1, 2.5, 4};
  std::vector<Behaviour> campaign_behaviours = {Behaviour::distracted, Behaviour::aggressive};
  int campaign_seeds = 20;
  int jobs = 0;  // 0: one per core
};

// False with a message for the user; `help` set for --help.
bool parse_sil_options(int argc, char** argv, SilOptions& out, std::string& error, bool& help);
const char* sil_usage();

}  // namespace vigil::sim
