#pragma once
// vigil-sil --campaign: T_adv x behaviour x seed, one child process per run,
// as many at once as there are cores; then a table and a plot.
#include <string>

#include "sim_mujoco/sil/sil_options.hpp"

namespace vigil::sim {

int run_campaign(const SilOptions& o, const std::string& self_exe, const std::string& scripts_dir);

}  // namespace vigil::sim
