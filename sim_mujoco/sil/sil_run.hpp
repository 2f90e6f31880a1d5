#pragma once
// One SIL run: the unchanged firmware loop against the MuJoCo world.
#include <string>

#include "sim_mujoco/sil/sil_options.hpp"

namespace vigil::sim {

// Writes log.jsonl, summary.json (and the plots) into o.out_dir. Returns
// the process exit code: 0 for a run that completed (collisions are a
// finding, not an error), 2 for bad input (a message on stderr).
int run_sil(const SilOptions& o, const std::string& program_dir);

}  // namespace vigil::sim
