// vigil-sil: software in the loop. The firmware's planner loop, unchanged,
// drives a MuJoCo car among other agents with their own behaviours.
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sim_mujoco/sil/campaign.hpp"
#include "sim_mujoco/sil/sil_options.hpp"
#include "sim_mujoco/sil/sil_run.hpp"

int main(int argc, char** argv) {
  using namespace vigil::sim;
  SilOptions o;
  std::string error;
  bool help = false;
  if (!parse_sil_options(argc, argv, o, error, help)) {
    std::fprintf(stderr, "vigil-sil: %s\n%s", error.c_str(), sil_usage());
    return 2;
  }
  if (help) {
    std::printf("%s", sil_usage());
    return 0;
  }
  if (o.models_dir.empty()) o.models_dir = VIGIL_SIM_MODELS_DIR;
  char self[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (o.campaign)
    return run_campaign(o, n > 0 ? std::string(self, std::size_t(n)) : argv[0],
                        VIGIL_SIM_SCRIPTS_DIR);
  const int code = run_sil(o, o.models_dir);
  if (code == 0 && o.plots) {
    const std::string cmd = std::string("/usr/bin/python3 '") + VIGIL_SIM_SCRIPTS_DIR +
                            "/plot_sil.py' '" + o.out_dir + "'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "vigil-sil: plotting failed (needs Debian's python3-matplotlib)\n");
      return 1;
    }
  }
  return code;
}
