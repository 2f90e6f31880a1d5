#pragma once
// The receding-horizon loop of math.md §7 as the tests run it: a cold solve,
// then kResolves times x_0 <- the plan's x[1], shift by one step, warm
// re-solve; what happened is counted in a Record.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>

#include "planner/scenarios/game_settings.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"
#include "solver_checks.hpp"

namespace vigil::planner::test {

constexpr int kResolves = 200;

template <typename WS>
bool finite(const WS& ws) {
  const auto& st = ws.stats;
  for (double c : st.cost)
    if (!std::isfinite(c)) return false;
  return test::solution_is_finite(ws) && test::stats_have_no_nan(st) &&
         std::isfinite(st.max_violation) && std::isfinite(st.merit);
}

struct Record {
  int cold_iterations = 0;
  SolveStatus cold_status = SolveStatus::invalid_input;
  long warm_iterations = 0;
  int max_warm_iterations = 0;
  int count[6] = {};         // warm solves per SolveStatus
  int first_failure = -1;    // first re-solve that diverged, was rejected or went non-finite
  int non_finite = 0;        // re-solves with a NaN/Inf anywhere in the result
  int window_errors = 0;     // re-solves whose adversarial window is not where it should be
  int first_converged = -1;  // first re-solve that converged
  int predicted = 0;         // re-solves whose first step was the predictor
  std::array<int, kResolves> iterations{};  // of each re-solve
  int dishonest = 0;         // "converged" with a constraint violated beyond tol
  // From the first convergence on: worst violation.
  double max_violation_after_first_converged = -1e300;
};

template <typename Spec>
typename IlqSolver<Spec>::WS& workspace() {
  static typename IlqSolver<Spec>::WS ws;  // too large for a thread's stack
  return ws;
}

// Cold solve, then kResolves times: x0 <- the plan's x[1] (the state the ego
// measures one step later if everyone follows the plan), shift by one, resolve.
// Failures are counted rather than asserted one by one, so that a bad run
// prints one line per kind of failure.
template <typename Spec>
Record receding(Spec& spec) {
  using Solver = IlqSolver<Spec>;
  auto& ws = workspace<Spec>();
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  Record run;
  const auto& cold = Solver::solve(spec, ws, opt);
  run.cold_iterations = cold.iterations;
  run.cold_status = cold.status;
  const Window w0 = spec.window[1];
  for (int r = 1; r <= kResolves; ++r) {
    spec.x0 = ws.solution.x[1];
    shift_solution(spec, ws, 1);
    const bool absolute = spec.anchor == WindowAnchor::absolute;
    const Window expect =
        absolute ? Window{std::max(0, w0.begin - r), std::max(0, w0.end - r)} : w0;
    if (spec.window[1].begin != expect.begin || spec.window[1].end != expect.end ||
        spec.window[0].begin != spec.window[0].end)  // the ego's stays empty
      ++run.window_errors;
    const auto& st = Solver::resolve(spec, ws, opt);
    const bool failed = !st.warm_started || st.status == SolveStatus::invalid_input ||
                        st.status == SolveStatus::diverged || !ws.has_solution;
    const bool nan = !finite(ws);
    run.non_finite += nan;
    if ((failed || nan) && run.first_failure < 0) run.first_failure = r;
    run.warm_iterations += st.iterations;
    run.iterations[r - 1] = st.iterations;
    run.predicted += st.predicted;
    run.max_warm_iterations = std::max(run.max_warm_iterations, st.iterations);
    ++run.count[int(st.status)];
    if (st.status == SolveStatus::converged && run.first_converged < 0) run.first_converged = r;
    // Judged on the plan itself, recomputed from math.md: the solver's own
    // max_violation is what its status was decided on.
    if (st.status == SolveStatus::converged &&
        !(plan_violation_by_math_md(spec, ws) <= opt.tol_constraint))
      ++run.dishonest;
    if (run.first_converged >= 0)
      run.max_violation_after_first_converged =
          std::max(run.max_violation_after_first_converged, st.max_violation);
  }
  return run;
}

// The properties every variant shares: nothing failed, nothing non-finite,
// windows where they belong.
inline void expect_no_failure(const Record& run) {
  EXPECT_EQ(run.count[int(SolveStatus::diverged)], 0)
      << "first failure at re-solve " << run.first_failure;
  EXPECT_EQ(run.count[int(SolveStatus::invalid_input)], 0);
  EXPECT_EQ(run.non_finite, 0) << "first failure at re-solve " << run.first_failure;
  EXPECT_EQ(run.window_errors, 0);
  EXPECT_EQ(run.first_failure, -1);
}

inline std::ostream& operator<<(std::ostream& os, const Record& run) {
  os << "cold " << to_string(run.cold_status) << " in " << run.cold_iterations
     << " iterations; warm total " << run.warm_iterations << " (max " << run.max_warm_iterations
     << "); statuses:";
  for (int s = 0; s < 6; ++s)
    if (run.count[s]) os << ' ' << to_string(SolveStatus(s)) << '=' << run.count[s];
  return os << "; first converged " << run.first_converged << ", worst violation since "
            << run.max_violation_after_first_converged;
}

inline double mean_warm(const Record& run) { return double(run.warm_iterations) / kResolves; }

inline int median_warm(const Record& run) {
  std::array<int, kResolves> sorted = run.iterations;
  std::sort(sorted.begin(), sorted.end());
  return sorted[kResolves / 2];
}

}  // namespace vigil::planner::test
