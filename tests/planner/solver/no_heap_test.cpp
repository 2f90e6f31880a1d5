// A solve allocates nothing (style.md: one Workspace, no malloc inside a
// solve). Every allocation entry point of this executable is replaced by a
// counting one; the counters are armed only around the solver call, and
// Eigen's own run-time switch (EIGEN_RUNTIME_NO_MALLOC) is off there too.
//
// Eigen: the planner's interface defines EIGEN_NO_MALLOC, which Eigen checks
// before EIGEN_RUNTIME_NO_MALLOC and which hides set_is_malloc_allowed(). This
// TU replaces it with the run-time switch (CMake defines
// EIGEN_RUNTIME_NO_MALLOC for this target). Both only act through
// eigen_assert, i.e. in builds without NDEBUG (host-debug); in Release the
// counters below are the check. The solver's kernels come prebuilt
// (planner/prebuilt/kernels.hpp) with the planner's EIGEN_NO_MALLOC: there
// any Eigen heap use asserts whether or not the switch is armed.
#ifdef EIGEN_NO_MALLOC
#undef EIGEN_NO_MALLOC
#endif
#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "the no-heap test needs EIGEN_RUNTIME_NO_MALLOC (set by tests/solver/CMakeLists.txt)"
#endif

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"
#include "solver_checks.hpp"

#include "support/counting_allocator.hpp"

using vigil::test::AllocationCounts;
using vigil::test::g_count;
using vigil::test::g_sink;
using vigil::test::NoHeapRegion;
using Counters = AllocationCounts;

namespace vigil::planner {
namespace {

using Spec = scenario::OncomingSpec<double, 150>;
using Solver = IlqSolver<Spec>;

void expect_none(const Counters& c) {
  EXPECT_EQ(c.news, 0);
  EXPECT_EQ(c.deletes, 0);
  EXPECT_EQ(c.mallocs, 0);
  EXPECT_EQ(c.frees, 0);
}

// Expires on its n-th poll: the solver's deadline path (best-iterate copy).
struct PollDeadline {
  int remaining;
  bool expired() { return --remaining < 0; }
};

Solver::WS& workspace() {
  static Solver::WS ws;
  return ws;
}

TEST(NoHeap, HookCountsDeliberateAllocations) {
  NoHeapRegion region;
  int* p = new int(7);
  g_sink = p;
  delete p;
  {
    std::vector<int> v(10);
    g_sink = v.data();
  }
  void* m = std::malloc(16);
  g_sink = m;
  std::free(m);
  const Counters c = region.disarm();
  EXPECT_EQ(c.news, 2);  // new int, the vector's buffer
  EXPECT_EQ(c.deletes, 2);
  // operator new forwards to malloc, so malloc sees those two plus its own.
  EXPECT_EQ(c.mallocs, vigil::test::kCountsMalloc ? 3 : 0);
  EXPECT_EQ(c.frees, vigil::test::kCountsMalloc ? 3 : 0);
  g_count = Counters{};
}

TEST(NoHeap, ColdSolveAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(0);
  const SolverOptions<double> opt;
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_EQ(st.status, SolveStatus::converged);
  EXPECT_GT(st.iterations, 1);
}

// A solve that ends short of success returns the least-violating iterate
// (a copy in finish): T_adv = 2.5 s, the hard case, with a budget of a few
// iterations, which also keeps the sanitizer build quick.
TEST(NoHeap, UnfinishedSolveAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(steps_before(2.5, 0.1));
  SolverOptions<double> opt;
  opt.max_iterations = 4;
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_NE(st.status, SolveStatus::converged);
}

// Receding horizon (math.md §7): shift_solution (absolute anchor, so
// shift_windows runs too) and three warm resolves. The benign game keeps the
// sanitizer build quick; receding_horizon_test covers the window motion.
TEST(NoHeap, ShiftAndWarmResolveAllocateNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(0);
  spec.anchor = WindowAnchor::absolute;
  const SolverOptions<double> opt;
  Solver::solve(spec, ws, opt);
  NoHeapRegion region;
  for (int r = 0; r < 3; ++r) {
    spec.x0 = ws.solution.x[1];
    shift_solution(spec, ws, 1);
    Solver::resolve(spec, ws, opt);
  }
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_TRUE(ws.stats.warm_started);
  EXPECT_GT(ws.stats.iterations, 0);
}

TEST(NoHeap, SolveWithDeadlineAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(0);
  const SolverOptions<double> opt;
  PollDeadline deadline{20};
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt, deadline);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_EQ(st.status, SolveStatus::deadline);
}

// The intersection (N = 3) is the game whose backward pass takes all three
// LQ forms: coupled while a proximity row to the left turner is broken,
// on the ego-pedestrian group, and player by player after the last
// coupling. Its benign-prediction cold start rolls out lane-keeping
// controllers first. Budgets of a few iterations keep the sanitizer build
// quick; the first iterations are the coupled ones.
TEST(NoHeap, IntersectionSolvesFromEitherColdStartAllocateNothing) {
  using ISpec = scenario::IntersectionSpec<double, 150>;
  using ISolver = IlqSolver<ISpec>;
  static ISolver::WS ws;
  static ISpec spec = scenario::intersection<double, 150>(steps_before(0.5, 0.1));
  for (const ColdStart start : {ColdStart::settle, ColdStart::others_keep_lanes}) {
    SolverOptions<double> opt;
    opt.max_iterations = 6;
    opt.cold_start = start;
    NoHeapRegion region;
    const int cold_iterations = ISolver::solve(spec, ws, opt).iterations;
    spec.x0 = ws.solution.x[1];
    shift_solution(spec, ws, 1);
    ISolver::resolve(spec, ws, opt);
    const Counters c = region.disarm();
    expect_none(c);
    EXPECT_EQ(cold_iterations, 6);
    spec = scenario::intersection<double, 150>(steps_before(0.5, 0.1));
  }
}

TEST(NoHeap, RejectedInputAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(-1);
  const SolverOptions<double> opt;
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_EQ(st.status, SolveStatus::invalid_input);
}

}  // namespace
}  // namespace vigil::planner
