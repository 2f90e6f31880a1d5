#include "solve_args.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace vigil::tools {

const char* const kSolveUsage =
    "usage: vigil-solve --scenario oncoming|intersection|merge --t-adv SECONDS\n"
    "                   [--steps 100|150] [--warm-start FILE.json] [SOLVER OPTIONS]\n"
    "                   --out FILE.json\n"
    "       vigil-solve --scenario-file SCENARIO.json [--t-adv SECONDS] [--steps 100|150]\n"
    "                   [--warm-start FILE.json] [SOLVER OPTIONS] --out FILE.json\n"
    "       vigil-solve --dump-scenario oncoming|intersection [--t-adv SECONDS] --out "
    "SCENARIO.json\n"
    "solver options: --max-iterations N, --tol-x M (convergence step, m, rad, m/s),\n"
    "                --polish-step-floor ETA (in (0, 1]; 1: no relaxed steps),\n"
    "                --cold-start settle|others-keep-lanes (the first plan of a cold solve;\n"
    "                by default the game's own: others-keep-lanes for intersection)\n";

namespace {

bool parse_double(const char* s, double& v) {
  char* end = nullptr;
  v = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(v);
}

bool parse_int(const char* s, int& v) {
  char* end = nullptr;
  const long l = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || l < -1000000 || l > 1000000) return false;
  v = int(l);
  return true;
}

}  // namespace

std::string parse_solve_args(int argc, const char* const* argv, SolveArgs& args) {
  bool have_t_adv = false;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") return "help";
    if (i + 1 >= argc) return "option " + flag + " needs a value";
    const char* value = argv[++i];
    if (flag == "--scenario") {
      args.scenario = value;
      if (args.scenario != "oncoming" && args.scenario != "intersection" &&
          args.scenario != "merge")
        return "unknown scenario \"" + args.scenario + "\" (oncoming, intersection, merge)";
    } else if (flag == "--scenario-file") {
      args.scenario_file = value;
    } else if (flag == "--dump-scenario") {
      args.dump_scenario = value;
      if (args.dump_scenario != "oncoming" && args.dump_scenario != "intersection")
        return "--dump-scenario writes a built-in scenario: oncoming or intersection, got \"" +
               args.dump_scenario + "\"";
    } else if (flag == "--t-adv") {
      if (!parse_double(value, args.t_adv_s))
        return "--t-adv needs a number of seconds, got \"" + std::string(value) + "\"";
      have_t_adv = true;
    } else if (flag == "--steps") {
      if (!parse_int(value, args.steps) || (args.steps != 100 && args.steps != 150))
        return "--steps must be 100 or 150 (horizons are fixed at compile time), got \"" +
               std::string(value) + "\"";
    } else if (flag == "--warm-start") {
      args.warm_start = value;
    } else if (flag == "--max-iterations") {
      if (!parse_int(value, args.max_iterations) || args.max_iterations < 1)
        return "--max-iterations needs a positive integer, got \"" + std::string(value) + "\"";
    } else if (flag == "--tol-x") {
      if (!parse_double(value, args.tol_x) || !(args.tol_x > 0))
        return "--tol-x needs a positive number (m, rad, m/s), got \"" + std::string(value) + "\"";
    } else if (flag == "--polish-step-floor") {
      if (!parse_double(value, args.polish_step_floor) || !(args.polish_step_floor > 0) ||
          args.polish_step_floor > 1)
        return "--polish-step-floor needs a number in (0, 1], got \"" + std::string(value) + "\"";
    } else if (flag == "--cold-start") {
      const std::string start = value;
      if (start != "settle" && start != "others-keep-lanes")
        return "--cold-start is settle or others-keep-lanes, got \"" + start + "\"";
      args.cold_start =
          start == "settle" ? planner::ColdStart::settle : planner::ColdStart::others_keep_lanes;
    } else if (flag == "--out") {
      args.out = value;
    } else {
      return "unknown option " + flag;
    }
  }
  args.t_adv_given = have_t_adv;
  const int sources = int(!args.scenario.empty()) + int(!args.scenario_file.empty()) +
                      int(!args.dump_scenario.empty());
  if (sources > 1) return "give one of --scenario, --scenario-file and --dump-scenario";
  if (sources == 0) return "--scenario is required (or --scenario-file, --dump-scenario)";
  if (!args.dump_scenario.empty() && !args.warm_start.empty())
    return "--dump-scenario solves nothing: --warm-start does not apply";
  // A file carries its own t_adv_s; a dump defaults to vigil-sil's 2.5 s.
  if (!args.scenario.empty() && !have_t_adv) return "--t-adv is required";
  if (args.out.empty()) return "--out is required";
  return {};
}

}  // namespace vigil::tools
