#pragma once
// Command line of vigil-solve, parsed into plain values with one message per
// mistake.
#include <optional>
#include <string>

#include "planner/solver/options.hpp"

namespace vigil::tools {

struct SolveArgs {
  std::string scenario;
  std::string scenario_file;  // a vigil.scenario/1 file instead of a built-in scenario
  std::string dump_scenario;  // a built-in scenario to write as a file, nothing solved
  double t_adv_s = -1.0;
  bool t_adv_given = false;  // a scenario file's own t_adv_s holds unless --t-adv is given
  int steps = 150;
  std::string warm_start;  // empty: cold start
  std::string out;
  int max_iterations = 0;          // 0: the solver's default
  double tol_x = 0;                // 0: the solver's default (m, rad, m/s)
  double polish_step_floor = 0;    // 0: the solver's default; 1: no relaxed steps
  // The first plan of a cold solve as given; none: the game's own
  // (planner/scenarios/game_settings.hpp).
  std::optional<planner::ColdStart> cold_start;
};

// Returns an empty string on success or the reason the arguments are wrong.
std::string parse_solve_args(int argc, const char* const* argv, SolveArgs& args);

extern const char* const kSolveUsage;

}  // namespace vigil::tools
