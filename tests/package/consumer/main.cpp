// Solves the oncoming game with the installed headers (and the prebuilt
// kernels, where the package has them), built as firmware would build it:
// -fno-exceptions -fno-rtti, Eigen without heap.
#include <cstdio>

#include "firmware/planner_loop.hpp"
#include "hal/fake/fake_clock.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"

int main() {
  using namespace vigil::planner;
  using Solver = IlqSolver<scenario::OncomingSpec<double, 150>>;
  static Solver::WS ws;
  const auto& st = Solver::solve(scenario::oncoming<double, 150>(0), ws, {});
  std::printf(
      "vigil-consumer: oncoming T_adv 0 s: %s in %d iterations, max violation %.2e, "
      "workspace %zu B\n",
      to_string(st.status), st.iterations, double(st.max_violation), sizeof ws);
  return st.status == SolveStatus::converged ? 0 : 1;
}
