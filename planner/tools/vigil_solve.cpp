// vigil-solve: one game solve to a vigil.solution/1 file (host tool), or a
// built-in scenario written out as a scenario file.
#include <cstdio>
#include <fstream>

#include "scenario_file.hpp"
#include "solve_args.hpp"
#include "solve_scenario.hpp"

namespace {

using namespace vigil::tools;

int dump_scenario(const SolveArgs& args) {
  Scenario s;
  builtin_scenario(args.dump_scenario, args.t_adv_given ? args.t_adv_s : 2.5, s);
  std::ofstream out(args.out);
  if (!out) {
    std::fprintf(stderr, "vigil-solve: cannot write %s\n", args.out.c_str());
    return 2;
  }
  out << scenario_json(s);
  out.close();
  if (!out) {
    std::fprintf(stderr, "vigil-solve: writing %s failed\n", args.out.c_str());
    return 2;
  }
  std::printf("%s scenario (t_adv_s %.2f) -> %s\n", s.game.c_str(), s.t_adv_s, args.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  SolveArgs args;
  const std::string why = parse_solve_args(argc, argv, args);
  if (why == "help") {
    std::fputs(kSolveUsage, stdout);
    return 0;
  }
  if (!why.empty()) {
    std::fprintf(stderr, "vigil-solve: %s\n%s", why.c_str(), kSolveUsage);
    return 2;
  }
  if (!args.dump_scenario.empty()) return dump_scenario(args);
  if (!args.scenario_file.empty()) {
    Scenario file;  // the game's names point into it: it lives until main returns
    const std::string bad = read_scenario_file(args.scenario_file, file);
    if (!bad.empty()) {
      std::fprintf(stderr, "vigil-solve: scenario file %s: %s\n", args.scenario_file.c_str(),
                   bad.c_str());
      return 2;
    }
    args.scenario = file.game;  // the solution file names the compiled game it solved
    if (!args.t_adv_given) args.t_adv_s = file.t_adv_s;
    if (file.game == "intersection") return solve_intersection(args, &file);
    return solve_oncoming(args, &file);
  }
  if (args.scenario == "oncoming") return solve_oncoming(args);
  if (args.scenario == "intersection") return solve_intersection(args);
  return solve_merge(args);
}
