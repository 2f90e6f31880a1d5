#pragma once
// Command line of vigil-solve, parsed into plain values with one message per
// mistake.
#include <string>

namespace vigil::tools {

struct SolveArgs {
  std::string scenario;
  double t_adv_s = -1.0;
  int steps = 150;
  std::string warm_start;  // empty: cold start
  std::string out;
  int max_iterations = 0;  // 0: the solver's default
};

// Returns an empty string on success or the reason the arguments are wrong.
std::string parse_solve_args(int argc, const char* const* argv, SolveArgs& args);

extern const char* const kSolveUsage;

}  // namespace vigil::tools
