#include "sim_mujoco/sil/sil_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "firmware/loop_config.hpp"

namespace vigil::sim {
namespace {

bool number(const char* text, double lo, double hi, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(out) && out >= lo && out <= hi;
}

bool list_of_numbers(const std::string& text, double lo, double hi, std::vector<double>& out) {
  out.clear();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double v = 0;
    if (!number(item.c_str(), lo, hi, v)) return false;
    out.push_back(v);
  }
  return !out.empty();
}

template <typename T>
bool has_repeats(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

}  // namespace

const char* sil_usage() {
  return "usage: vigil-sil [--scenario oncoming|intersection | --scenario-file FILE.json] [--t-adv "
         "S]\n"
         "                [--behavior cooperative|distracted|aggressive|replay|yielding]\n"
         "                [--seed N] [--duration S] [--telemetry [--domain N]] [--out DIR] "
         "[--replay FILE.csv]\n"
         "                [--noise-m M] [--latency-s S] [--dropout-rate P] [--nan-window A,B] "
         "[--no-plots] [--quiet]\n"
         "                [--compute-scale F] [--models DIR]\n"
         "       vigil-sil --campaign [--scenario NAME | --scenario-file FILE.json] [--t-adv-list "
         "0,1,2.5,4]\n"
         "                [--behaviors distracted,aggressive]\n"
         "                [--seeds 20] [--duration S] [--jobs N] [--replay FILE.csv] [--noise-m "
         "M]\n"
         "                [--latency-s S] [--dropout-rate P] [--nan-window A,B] [--compute-scale "
         "F]\n"
         "                [--models DIR] [--no-plots] --out DIR\n"
         "Runs the unchanged firmware loop against a MuJoCo world in lockstep (faster than real\n"
         "time, repeatable) and writes log.jsonl, summary.json and PNG plots into DIR (one run:\n"
         "build/sil by default, relative to the current folder). --models DIR reads the MJCF\n"
         "models from DIR instead of the source tree's sim_mujoco/models.\n";
}

bool parse_sil_options(int argc, char** argv, SilOptions& o, std::string& error, bool& help) {
  help = false;
  bool scenario_given = false, out_given = false;
  // A campaign crosses its lists; one run takes one of each. A flag of the
  // other kind would be ignored, so it is an error instead.
  std::string one_run_flag, campaign_flag;
  for (int a = 1; a < argc; ++a) {
    const std::string flag = argv[a];
    const bool has = a + 1 < argc;
    const char* value = has ? argv[a + 1] : "";
    auto need = [&](const char* what) {
      error = has ? "bad value '" + std::string(value) + "' for " + flag + ": expected " + what
                  : flag + " needs a value (" + what + ")";
      return false;
    };
    double v = 0;
    if (flag == "--help" || flag == "-h") {
      help = true;
      return true;
    } else if (flag == "--telemetry") {
      o.telemetry = true;
      continue;
    } else if (flag == "--campaign") {
      o.campaign = true;
      continue;
    } else if (flag == "--no-plots") {
      o.plots = false;
      continue;
    } else if (flag == "--quiet") {
      o.quiet = true;
      continue;
    }
    if (!has) return need("a value");
    if (flag == "--t-adv" || flag == "--behavior" || flag == "--behaviour" || flag == "--seed")
      one_run_flag = flag;
    if (flag == "--t-adv-list" || flag == "--behaviors" || flag == "--behaviours" ||
        flag == "--seeds" || flag == "--jobs")
      campaign_flag = flag;
    if (flag == "--scenario") {
      if (std::strcmp(value, "oncoming") != 0 && std::strcmp(value, "intersection") != 0)
        return need("oncoming or intersection");
      o.scenario = value;
      scenario_given = true;
    } else if (flag == "--scenario-file") {
      o.scenario_file = value;
    } else if (flag == "--t-adv") {
      if (!number(value, 0, 15, v)) return need("seconds in [0, 15]");
      o.t_adv_s = v;
      o.t_adv_given = true;
    } else if (flag == "--behavior" || flag == "--behaviour") {
      if (!parse_behaviour(value, o.behaviour))
        return need("cooperative, distracted, aggressive, replay or yielding");
    } else if (flag == "--seed") {
      if (!number(value, 0, 1e15, v) || v != std::floor(v)) return need("a whole number >= 0");
      o.seed = std::uint64_t(v);
      o.sensors.seed = o.seed;
    } else if (flag == "--duration") {
      // Whole cycles: a run ends where a cycle would start.
      const double cycle_s = double(firmware::LoopConfig{}.replan_period_us) * 1e-6;
      if (!number(value, cycle_s, 600, v) ||
          std::fabs(v / cycle_s - std::round(v / cycle_s)) > 1e-9) {
        char what[96];
        std::snprintf(what, sizeof what, "seconds in [%g, 600], a whole number of %g s cycles",
                      cycle_s, cycle_s);
        return need(what);
      }
      o.duration_s = v;
    } else if (flag == "--domain") {
      if (!number(value, 0, 4e9, v) || v != std::floor(v))
        return need("a DDS domain id (a whole number)");
      o.domain = long(v);
    } else if (flag == "--out") {
      o.out_dir = value;
      out_given = true;
    } else if (flag == "--replay") {
      o.replay_file = value;
    } else if (flag == "--models") {
      o.models_dir = value;
    } else if (flag == "--noise-m") {
      if (!number(value, 0, 10, v)) return need("metres in [0, 10]");
      o.sensors.position_noise_m = v;
      o.sensors.heading_noise_rad = v * 0.02;
      o.sensors.speed_noise_m_s = v * 0.2;
    } else if (flag == "--latency-s") {
      if (!number(value, 0, 0.25, v)) return need("seconds in [0, 0.25]");
      o.sensors.latency_s = v;
    } else if (flag == "--dropout-rate") {
      if (!number(value, 0, 1, v)) return need("a probability in [0, 1]");
      o.sensors.dropout_rate = v;
    } else if (flag == "--nan-window") {
      std::vector<double> w;
      if (!list_of_numbers(value, 0, 600, w) || w.size() != 2 || !(w[0] < w[1]))
        return need("FROM,UNTIL seconds with FROM < UNTIL");
      o.sensors.nan_from_s = w[0];
      o.sensors.nan_until_s = w[1];
    } else if (flag == "--t-adv-list") {
      // Each once: two runs of one T_adv, behaviour and seed would share a folder.
      if (!list_of_numbers(value, 0, 15, o.campaign_t_adv) || has_repeats(o.campaign_t_adv))
        return need("comma-separated seconds in [0, 15], each once");
    } else if (flag == "--behaviors" || flag == "--behaviours") {
      o.campaign_behaviours.clear();
      std::stringstream in(value);
      std::string item;
      while (std::getline(in, item, ',')) {
        Behaviour b;
        if (!parse_behaviour(item, b)) return need("comma-separated behaviours");
        o.campaign_behaviours.push_back(b);
      }
      if (o.campaign_behaviours.empty() || has_repeats(o.campaign_behaviours))
        return need("comma-separated behaviours, each once");
    } else if (flag == "--seeds") {
      if (!number(value, 1, 10000, v) || v != std::floor(v))
        return need("a whole number in [1, 10000]");
      o.campaign_seeds = int(v);
    } else if (flag == "--compute-scale") {
      if (!number(value, 0.01, 1000, v)) return need("a factor in [0.01, 1000]");
      o.compute_scale = v;
    } else if (flag == "--jobs") {
      if (!number(value, 1, 256, v) || v != std::floor(v))
        return need("a whole number in [1, 256]");
      o.jobs = int(v);
    } else {
      error = "unknown argument '" + flag + "'";
      return false;
    }
    ++a;
  }
  if (scenario_given && !o.scenario_file.empty()) {
    error = "give --scenario NAME or --scenario-file FILE.json, not both";
    return false;
  }
  if (o.campaign && !one_run_flag.empty()) {
    error =
        one_run_flag + " is for one run; a campaign takes --t-adv-list, --behaviors and --seeds";
    return false;
  }
  if (!o.campaign && !campaign_flag.empty()) {
    error = campaign_flag + " is for --campaign";
    return false;
  }
  if (o.campaign && (o.telemetry || o.domain >= 0)) {
    // Its runs are children running at once; one link each would interleave.
    error = "--telemetry and --domain are for one run, not --campaign";
    return false;
  }
  // Each of these would otherwise be ignored without a word.
  if (o.campaign && !out_given) {
    error = "--campaign needs --out DIR (one run's default, build/sil, is the main job's folder)";
    return false;
  }
  if (o.domain >= 0 && !o.telemetry && !o.campaign) {
    error = "--domain is for --telemetry";
    return false;
  }
  const bool replays = o.campaign
                           ? std::find(o.campaign_behaviours.begin(), o.campaign_behaviours.end(),
                                       Behaviour::replay) != o.campaign_behaviours.end()
                           : o.behaviour == Behaviour::replay;
  if (!o.replay_file.empty() && !replays) {
    error = o.campaign ? "--replay is for a campaign whose --behaviors include replay"
                       : "--replay is for --behavior replay";
    return false;
  }
  if (o.behaviour == Behaviour::replay && o.replay_file.empty() && !o.campaign) {
    error = "--behavior replay needs --replay FILE.csv (lines t,x,y,v)";
    return false;
  }
  return true;
}

}  // namespace vigil::sim
