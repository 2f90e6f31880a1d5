#pragma once
// One SIL run: the unchanged firmware loop against the MuJoCo world.
#include <string>

#include "sim_mujoco/sil/sil_options.hpp"

namespace vigil::sim {

// Writes log.jsonl, summary.json (and the plots) into o.out_dir. Returns
// the process exit code: 0 for a run that completed (collisions are a
// finding, not an error), 2 for bad input (a message on stderr).
int run_sil(const SilOptions& o, const std::string& program_dir);

// What would make run_sil(o) exit 2 before its first cycle, as its message
// (empty if nothing): the scenario file, read and made the game at the run's
// T_adv (its dt_s too), and the replay file. Not the MuJoCo models.
std::string check_run_inputs(const SilOptions& o);

}  // namespace vigil::sim
