// vigil-solve: one game solve to a vigil.solution/1 file (host tool).
#include <cstdio>

#include "solve_args.hpp"
#include "solve_scenario.hpp"

int main(int argc, char** argv) {
  using namespace vigil::tools;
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
  if (args.scenario == "oncoming") return solve_oncoming(args);
  if (args.scenario == "intersection") return solve_intersection(args);
  return solve_merge(args);
}
