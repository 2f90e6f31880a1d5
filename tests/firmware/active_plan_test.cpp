// The executed plan's copy round-trips what a warm start needs: after an
// unusable solve the workspace gets back the plan's operating point, gains,
// multipliers and the penalties they were reached with, not the failed
// solve's.
#include <gtest/gtest.h>

#include "firmware/active_plan.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"

namespace vigil::test {
namespace {

using Spec = planner::scenario::OncomingSpec<double, 150>;
using WS = planner::Workspace<Spec>;

TEST(ActivePlan, RestoreGivesBackThePlansStrategyMultipliersAndPenalties) {
  static WS ws;
  static firmware::ActivePlan<Spec> plan;
  constexpr int K = Spec::P::K;
  for (int k = 0; k <= K; ++k) ws.solution.x[k].setConstant(double(k));
  for (int k = 0; k < K; ++k) {
    ws.solution.u[k].setConstant(-double(k));
    ws.gain[k].setConstant(0.5 * k);
  }
  for (int k = 0; k <= K; ++k) ws.lambda[k].fill(2.0 * k);
  ws.mu.fill(10.0);
  plan.take(ws, 1234, false);

  // A failed solve rewrites all of it and grows the penalties to the cap.
  for (int k = 0; k <= K; ++k) ws.solution.x[k].setConstant(-1.0);
  for (int k = 0; k < K; ++k) ws.gain[k].setZero();
  for (int k = 0; k <= K; ++k) ws.lambda[k].fill(7.0);
  ws.mu.fill(1e6);
  ws.has_solution = false;

  plan.restore(ws);
  EXPECT_TRUE(ws.has_solution);
  EXPECT_EQ(ws.solution.x[K](0), double(K));
  EXPECT_EQ(ws.solution.u[3](0), -3.0);
  EXPECT_EQ(ws.gain[4](0, 0), 2.0);
  EXPECT_EQ(ws.lambda[5][0], 10.0);
  for (int r = 0; r < Spec::kMaxRows; ++r) EXPECT_EQ(ws.mu[r], 10.0) << "row " << r;
}

}  // namespace
}  // namespace vigil::test
