// The merge game at the horizons vigil-solve offers (one file per scenario so
// the heavy instantiations build in parallel).
#include "planner/scenarios/merge.hpp"
#include "solve_scenario.hpp"

namespace vigil::tools {

int solve_merge(const SolveArgs& args) {
  using namespace planner::scenario;
  if (args.steps == 100) return solve_and_write<MergeSpec<double, 100>>(args, &merge<double, 100>);
  return solve_and_write<MergeSpec<double, 150>>(args, &merge<double, 150>);
}

}  // namespace vigil::tools
