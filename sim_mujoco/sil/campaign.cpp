#include "sim_mujoco/sil/campaign.hpp"

#include "sim_mujoco/sil/sil_metrics.hpp"
#include "sim_mujoco/sil/sil_run.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

// The shortest decimal, with one decimal at least, that reads back as v:
// 2.5 -> "2.5", 0 -> "0.0", 0.15 -> "0.15". It names a run's folder and is
// what the run is given, so distinct T_adv never share a folder and a run
// has exactly the value it is filed under.
std::string exact(double v) {
  char b[48];
  for (int decimals = 1; decimals <= 20; ++decimals) {
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

pid_t spawn(const std::string& exe, const SilOptions& o, const Job& j) {
  std::vector<std::string> args = {exe,
                                   o.scenario_file.empty() ? "--scenario" : "--scenario-file",
                                   o.scenario_file.empty() ? o.scenario : o.scenario_file,
                                   "--t-adv",
                                   exact(j.t_adv_s),
                                   "--behavior",
                                   to_string(j.behaviour),
                                   "--seed",
                                   std::to_string(j.seed),
                                   "--duration",
                                   exact(o.duration_s),
                                   "--out",
                                   j.dir,
                                   "--no-plots",
                                   "--quiet"};
  if (!o.models_dir.empty()) args.insert(args.end(), {"--models", o.models_dir});
  if (j.behaviour == Behaviour::replay) args.insert(args.end(), {"--replay", o.replay_file});
  if (o.compute_scale > 0) args.insert(args.end(), {"--compute-scale", exact(o.compute_scale)});
  // The sensor faults as given (each run seeds them with its own --seed).
  const SensorModel clean;
  const SensorModel& s = o.sensors;
  if (s.position_noise_m != clean.position_noise_m)
    args.insert(args.end(), {"--noise-m", exact(s.position_noise_m)});
  if (s.latency_s != clean.latency_s) args.insert(args.end(), {"--latency-s", exact(s.latency_s)});
  if (s.dropout_rate != clean.dropout_rate)
    args.insert(args.end(), {"--dropout-rate", exact(s.dropout_rate)});
  if (s.nan_from_s != clean.nan_from_s || s.nan_until_s != clean.nan_until_s)
    args.insert(args.end(), {"--nan-window", exact(s.nan_from_s) + "," + exact(s.nan_until_s)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

// How a child ended, for a message: "exit 2", "signal 11 (Segmentation fault)".
std::string how_it_ended(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return "wait status " + std::to_string(status);
}

}  // namespace

int run_campaign(const SilOptions& o, const std::string& self_exe, const std::string& scripts_dir) {
  // What every run would refuse, refused once before any is started.
  for (double t : o.campaign_t_adv) {
    SilOptions run = o;
    run.t_adv_s = t;
    run.t_adv_given = true;
    const auto& b = o.campaign_behaviours;
    run.behaviour =
        std::find(b.begin(), b.end(), Behaviour::replay) != b.end() ? Behaviour::replay : b.front();
    const std::string why = check_run_inputs(run);
    if (!why.empty()) {
      std::fprintf(stderr, "vigil-sil --campaign: %s\n", why.c_str());
      return 2;
    }
  }
  std::error_code made;
  std::filesystem::create_directories(o.out_dir + "/runs", made);
  if (made) {
    std::fprintf(stderr, "vigil-sil --campaign: cannot create the output folder %s/runs: %s\n",
                 o.out_dir.c_str(), made.message().c_str());
    return 2;
  }
  std::vector<Job> jobs;
  for (double t : o.campaign_t_adv)
    for (Behaviour b : o.campaign_behaviours)
      for (int s = 1; s <= o.campaign_seeds; ++s) {
        std::ostringstream dir;
        dir << o.out_dir << "/runs/" << to_string(b) << "_tadv" << exact(t) << "_seed" << s;
        jobs.push_back({t, b, s, dir.str()});
      }
  const int parallel = o.jobs > 0 ? o.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  std::fprintf(stderr, "vigil-sil --campaign: %zu runs of %g s, %d at a time\n", jobs.size(),
               o.duration_s, parallel);
  std::map<pid_t, std::size_t> running;
  std::vector<bool> failed(jobs.size(), false);
  std::size_t next = 0, done = 0;
  int failures = 0;
  const bool tty = isatty(STDERR_FILENO) != 0;
  while (done < jobs.size()) {
    while (int(running.size()) < parallel && next < jobs.size()) {
      // An earlier campaign's results in the same --out must not pass for
      // this run's if it fails.
      std::error_code removed;
      std::filesystem::remove_all(jobs[next].dir, removed);
      if (removed) {
        std::fprintf(stderr, "vigil-sil --campaign: cannot clear %s: %s\n", jobs[next].dir.c_str(),
                     removed.message().c_str());
        return 2;
      }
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
    const std::size_t job = running[pid];
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      ++failures;
      failed[job] = true;
      std::fprintf(stderr, "%svigil-sil: run %s failed (%s)\n", tty ? "\n" : "",
                   jobs[job].dir.c_str(), how_it_ended(status).c_str());
    }
    running.erase(pid);
    ++done;
    // On a terminal one line, rewritten; into a file or a pipe, a line each.
    std::fprintf(stderr, "%svigil-sil --campaign: %zu/%zu runs done%s", tty ? "\r" : "", done,
                 jobs.size(), tty ? "" : "\n");
  }
  if (tty) std::fprintf(stderr, "\n");

  // Aggregate: one row per (behaviour, T_adv), of the runs that completed.
  json all = json::array();
  struct Row {
    int runs = 0, collisions = 0, rammed = 0, safe_stops = 0;
    std::vector<double> sep, progress, jerk, lat, solve_p99;
  };
  std::map<std::pair<int, double>, Row> rows;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& j = jobs[i];
    if (failed[i]) continue;
    std::ifstream in(j.dir + "/summary.json");
    json s = in ? json::parse(in, nullptr, false) : json();
    if (!s.is_object()) {
      ++failures;
      failed[i] = true;
      std::fprintf(stderr, "vigil-sil: run %s left no readable summary.json\n", j.dir.c_str());
      continue;
    }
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
        "| %s | %s | %d | %d (%.0f %%) | %d | %d | %.2f | %.2f | %.1f | %.2f | %.2f | %.2f |\n",
        to_string(Behaviour(key.first)), exact(key.second).c_str(), r.runs, r.collisions,
        100.0 * r.collisions / std::max(1, r.runs), r.rammed, r.safe_stops, median(r.sep),
        minimum(r.sep), median(r.progress), median(r.jerk), median(r.lat), median(r.solve_p99));
  std::ofstream out(o.out_dir + "/campaign.json");
  if (!(out << all.dump(1) << '\n') || !out.flush()) {
    std::fprintf(stderr, "vigil-sil --campaign: cannot write %s/campaign.json\n",
                 o.out_dir.c_str());
    return 2;
  }
  out.close();
  if (o.plots && !all.empty()) {
    const std::string cmd =
        "/usr/bin/python3 '" + scripts_dir + "/plot_campaign.py' '" + o.out_dir + "'";
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "vigil-sil: campaign plot failed\n");
  }
  if (failures > 0) {
    std::fprintf(stderr,
                 "vigil-sil --campaign: %d of %zu runs failed; the table and campaign.json hold "
                 "the other %zu\n",
                 failures, jobs.size(), jobs.size() - std::size_t(failures));
    return 1;
  }
  return 0;
}

}  // namespace vigil::sim
