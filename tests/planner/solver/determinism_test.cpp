// Reproducibility (math.md §8: the reference code stops on wall-clock budgets,
// so its results are not reproducible). The same input gives bit-identical
// output: trajectories, feedback gains, status, counters and costs, for a
// cold solve, a warm resolve, and a solve in a workspace that held another game.
#include <gtest/gtest.h>

#include <cstring>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"
#include "solver_checks.hpp"

namespace vigil::planner {
namespace {

using Spec = scenario::OncomingSpec<double, 150>;
using Solver = IlqSolver<Spec>;
constexpr int K = Spec::P::K;

template <typename T>
bool same_bytes(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Everything a caller reads from a solve, compared bit for bit. The stats
// struct has padding, so its fields are compared one by one (exact ==).
void expect_identical(const Solver::WS& a, const Solver::WS& b) {
  ASSERT_EQ(a.has_solution, b.has_solution);
  for (int k = 0; k <= K; ++k) ASSERT_TRUE(same_bytes(a.solution.x[k], b.solution.x[k])) << k;
  for (int k = 0; k < K; ++k) {
    ASSERT_TRUE(same_bytes(a.solution.u[k], b.solution.u[k])) << k;
    ASSERT_TRUE(same_bytes(a.gain[k], b.gain[k])) << k;
    ASSERT_TRUE(same_bytes(a.alpha[k], b.alpha[k])) << k;
  }
  ASSERT_TRUE(same_bytes(a.lambda, b.lambda));
  ASSERT_TRUE(same_bytes(a.mu, b.mu));
  const auto &sa = a.stats, &sb = b.stats;
  EXPECT_EQ(sa.status, sb.status);
  EXPECT_EQ(sa.input_error, sb.input_error);
  EXPECT_EQ(sa.iterations, sb.iterations);
  EXPECT_EQ(sa.outer_iterations, sb.outer_iterations);
  EXPECT_EQ(sa.backtracks, sb.backtracks);
  EXPECT_EQ(sa.regularised_steps, sb.regularised_steps);
  EXPECT_EQ(sa.warm_started, sb.warm_started);
  EXPECT_TRUE(same_bytes(sa.max_violation, sb.max_violation));
  EXPECT_EQ(sa.worst_row, sb.worst_row);
  EXPECT_EQ(sa.worst_step, sb.worst_step);
  EXPECT_TRUE(same_bytes(sa.merit, sb.merit));
  EXPECT_TRUE(same_bytes(sa.cost, sb.cost));
  EXPECT_EQ(sa.merit_count, sb.merit_count);
  EXPECT_EQ(sa.merit_dropped, sb.merit_dropped);
  EXPECT_TRUE(same_bytes(sa.merit_history, sb.merit_history));
}

struct Pair {
  Solver::WS a, b;
};
Pair& workspaces() {
  static Pair p;
  return p;
}

// T_adv = 0 converges; 2.5 s is the hard case (with the solver of commit
// 0b1246c it ends infeasible, through the least-violating-iterate path).
class Determinism : public ::testing::TestWithParam<double> {};

TEST_P(Determinism, ColdSolvesAreBitIdentical) {
  auto& [a, b] = workspaces();
  static Spec spec;
  spec = scenario::oncoming<double, 150>(steps_before(GetParam(), 0.1));
  const SolverOptions<double> opt;
  Solver::solve(spec, a, opt);
  Solver::solve(spec, b, opt);
  EXPECT_GT(a.stats.iterations, 1);
  expect_identical(a, b);
}

TEST_P(Determinism, WarmResolvesAreBitIdentical) {
  auto& [a, b] = workspaces();
  static Spec spec_a, spec_b;
  spec_a = scenario::oncoming<double, 150>(steps_before(GetParam(), 0.1));
  spec_a.anchor = WindowAnchor::absolute;
  spec_b = spec_a;
  const SolverOptions<double> opt;
  Solver::solve(spec_a, a, opt);
  Solver::solve(spec_b, b, opt);
  for (int r = 0; r < 5; ++r) {
    spec_a.x0 = a.solution.x[1];
    spec_b.x0 = b.solution.x[1];
    shift_solution(spec_a, a, 1);
    shift_solution(spec_b, b, 1);
    Solver::resolve(spec_a, a, opt);
    Solver::resolve(spec_b, b, opt);
    ASSERT_TRUE(a.stats.warm_started);
    expect_identical(a, b);
    if (HasFatalFailure()) return;
  }
}

// A cold solve depends on nothing the workspace held before.
TEST_P(Determinism, ColdSolveIgnoresWorkspaceHistory) {
  auto& [a, b] = workspaces();
  static Spec spec, other;
  spec = scenario::oncoming<double, 150>(steps_before(GetParam(), 0.1));
  other = scenario::oncoming<double, 150>(steps_before(GetParam() > 0 ? 0.0 : 2.5, 0.1));
  other.x0(3) = 6.0;  // a different ego speed, too
  const SolverOptions<double> opt;
  Solver::solve(other, b, opt);
  other.x0 = b.solution.x[1];
  shift_solution(other, b, 1);
  Solver::resolve(other, b, opt);  // b now holds another game's multipliers and gains
  Solver::solve(spec, a, opt);
  Solver::solve(spec, b, opt);
  expect_identical(a, b);
}

INSTANTIATE_TEST_SUITE_P(Oncoming, Determinism, ::testing::Values(0.0, 2.5),
                         [](const auto& info) { return info.param == 0.0 ? "Tadv0" : "Tadv2p5"; });

}  // namespace
}  // namespace vigil::planner
