// The intersection game at the horizons vigil-solve offers (one file per scenario so
// the heavy instantiations build in parallel).
#include "planner/scenarios/intersection.hpp"
#include "solve_scenario.hpp"

namespace vigil::tools {

int solve_intersection(const SolveArgs& args, const Scenario* file) {
  using namespace planner::scenario;
  if (args.steps == 100)
    return solve_and_write<IntersectionSpec<double, 100>>(args, &intersection<double, 100>, file);
  return solve_and_write<IntersectionSpec<double, 150>>(args, &intersection<double, 150>, file);
}

}  // namespace vigil::tools
