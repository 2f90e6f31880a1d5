// The planner in single precision, as an FPU-single MCU image would run it:
// the oncoming game at T_adv = 0 must converge in float too, and its plan
// must be the double plan to within what float round-off over K = 150 steps
// can explain.
#include <gtest/gtest.h>

#include <cmath>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"

namespace {

using namespace vigil::planner;

template <typename Scalar>
using Solver = IlqSolver<scenario::OncomingSpec<Scalar, 150>>;

TEST(FloatSolve, OncomingConvergesAndMatchesDouble) {
  static typename Solver<double>::WS wd;
  static typename Solver<float>::WS wf;
  const auto& sd = Solver<double>::solve(scenario::oncoming<double, 150>(0), wd, {});
  const auto& sf = Solver<float>::solve(scenario::oncoming<float, 150>(0), wf, {});
  ASSERT_EQ(sd.status, SolveStatus::converged);
  ASSERT_EQ(sf.status, SolveStatus::converged);
  EXPECT_LE(sf.max_violation, 1e-3f);
  // Measured: 1.5e-5 m worst position difference, costs equal to 3e-6
  // relative; both take 54 iterations. The bounds leave a factor ~70 (the
  // solves may stop at different iterates, each within tol_x = 1e-3 m).
  double worst_m = 0;
  for (int k = 0; k <= 150; ++k)
    for (int a : {0, 1, 6, 7})
      worst_m = std::max(worst_m, std::abs(double(wf.solution.x[k](a)) - wd.solution.x[k](a)));
  EXPECT_LT(worst_m, 1e-3) << "largest position difference float vs double (m)";
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(sf.cost[i], sd.cost[i], 2e-4 * std::abs(sd.cost[i]));
}

}  // namespace
