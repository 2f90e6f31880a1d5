// The oncoming game at the horizons vigil-solve offers (one file per scenario so
// the heavy instantiations build in parallel).
#include "planner/scenarios/oncoming.hpp"
#include "solve_scenario.hpp"

namespace vigil::tools {

int solve_oncoming(const SolveArgs& args, const Scenario* file) {
  using namespace planner::scenario;
  if (args.steps == 100)
    return solve_and_write<OncomingSpec<double, 100>>(args, &oncoming<double, 100>, file);
  return solve_and_write<OncomingSpec<double, 150>>(args, &oncoming<double, 150>, file);
}

}  // namespace vigil::tools
