#include "sim_mujoco/sil/campaign.hpp"

#include "sim_mujoco/sil/sil_metrics.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

extern char** environ;

namespace vigil::sim {
namespace {

using json = nlohmann::json;

struct Job {
  double t_adv_s;
  Behaviour behaviour;
  int seed;
  std::string dir;
};

std::string fmt(double v, int decimals) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

pid_t spawn(const std::string& exe, const SilOptions& o, const Job& j) {
  std::vector<std::string> args = {exe,
                                   o.scenario_file.empty() ? "--scenario" : "--scenario-file",
                                   o.scenario_file.empty() ? o.scenario : o.scenario_file,
                                   "--t-adv",
                                   fmt(j.t_adv_s, 3),
                                   "--behavior",
                                   to_string(j.behaviour),
                                   "--seed",
                                   std::to_string(j.seed),
                                   "--duration",
                                   fmt(o.duration_s, 3),
                                   "--out",
                                   j.dir,
                                   "--no-plots",
                                   "--quiet"};
  if (!o.models_dir.empty()) args.insert(args.end(), {"--models", o.models_dir});
  if (!o.replay_file.empty()) args.insert(args.end(), {"--replay", o.replay_file});
  if (o.compute_scale > 0) args.insert(args.end(), {"--compute-scale", fmt(o.compute_scale, 3)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

}  // namespace

int run_campaign(const SilOptions& o, const std::string& self_exe, const std::string& scripts_dir) {
  std::vector<Job> jobs;
  for (double t : o.campaign_t_adv)
    for (Behaviour b : o.campaign_behaviours)
      for (int s = 1; s <= o.campaign_seeds; ++s) {
        std::ostringstream dir;
        dir << o.out_dir << "/runs/" << to_string(b) << "_tadv" << fmt(t, 1) << "_seed" << s;
        jobs.push_back({t, b, s, dir.str()});
      }
  const int parallel = o.jobs > 0 ? o.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  std::fprintf(stderr, "vigil-sil --campaign: %zu runs of %.0f s, %d at a time\n", jobs.size(),
               o.duration_s, parallel);
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0, done = 0;
  int failures = 0;
  const bool tty = isatty(STDERR_FILENO) != 0;
  while (done < jobs.size()) {
    while (int(running.size()) < parallel && next < jobs.size()) {
      const pid_t pid = spawn(self_exe, o, jobs[next]);
      if (pid < 0) {
        std::fprintf(stderr, "vigil-sil: cannot start a run (%s)\n", self_exe.c_str());
        return 2;
      }
      running[pid] = next++;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      ++failures;
      std::fprintf(stderr, "%svigil-sil: run %s failed (status %d)\n", tty ? "\n" : "",
                   jobs[running[pid]].dir.c_str(), status);
    }
    running.erase(pid);
    ++done;
    // On a terminal one line, rewritten; into a file or a pipe, a line each.
    std::fprintf(stderr, "%svigil-sil --campaign: %zu/%zu runs done%s", tty ? "\r" : "", done,
                 jobs.size(), tty ? "" : "\n");
  }
  if (tty) std::fprintf(stderr, "\n");

  // Aggregate: one row per (behaviour, T_adv).
  json all = json::array();
  struct Row {
    int runs = 0, collisions = 0, rammed = 0, safe_stops = 0;
    std::vector<double> sep, progress, jerk, lat, solve_p99;
  };
  std::map<std::pair<int, double>, Row> rows;
  for (const Job& j : jobs) {
    std::ifstream in(j.dir + "/summary.json");
    if (!in) continue;
    json s = json::parse(in, nullptr, false);
    if (s.is_discarded()) continue;
    all.push_back(s);
    Row& r = rows[{int(j.behaviour), j.t_adv_s}];
    ++r.runs;
    r.collisions += s["collision"].get<bool>() ? 1 : 0;
    r.rammed +=
        s["collision"].get<bool>() && s["ego_speed_at_collision_m_s"].get<double>() <= kStandingM_S;
    r.safe_stops += s["final_mode"].get<std::string>() == "SAFE_STOP" ? 1 : 0;
    r.sep.push_back(s["min_separation_m"]);
    r.progress.push_back(s["progress_m"]);
    r.jerk.push_back(s["peak_jerk_m_s3"]);
    r.lat.push_back(s["peak_lateral_accel_m_s2"]);
    r.solve_p99.push_back(s["solve_ms"]["p99"]);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  auto minimum = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
  };
  std::printf(
      "| behaviour | T_adv (s) | runs | collisions | of them the ego standing | "
      "ended in SAFE_STOP | min sep. median (m) | min sep. worst (m) | progress median (m) | peak "
      "jerk median (m/s^3) | "
      "peak lat. acc. median (m/s^2) | solve p99 median (ms) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [key, r] : rows)
    std::printf(
        "| %s | %.1f | %d | %d (%.0f %%) | %d | %d | %.2f | %.2f | %.1f | %.2f | %.2f | %.2f |\n",
        to_string(Behaviour(key.first)), key.second, r.runs, r.collisions,
        100.0 * r.collisions / std::max(1, r.runs), r.rammed, r.safe_stops, median(r.sep),
        minimum(r.sep), median(r.progress), median(r.jerk), median(r.lat), median(r.solve_p99));
  std::filesystem::create_directories(o.out_dir);
  std::ofstream(o.out_dir + "/campaign.json") << all.dump(1) << '\n';
  if (o.plots) {
    const std::string cmd =
        "/usr/bin/python3 '" + scripts_dir + "/plot_campaign.py' '" + o.out_dir + "'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "vigil-sil: campaign plot failed\n");
  }
  if (failures > 0) {
    std::fprintf(stderr, "vigil-sil --campaign: %d runs failed\n", failures);
    return 1;
  }
  return 0;
}

}  // namespace vigil::sim
