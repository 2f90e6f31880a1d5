// Bad input and bad luck: NaN/Inf in x_0, a start inside the proximity
// radius, empty or zero-length lanes, T_adv outside [0, T], divergence and
// deadlines. Each gives a clear status, no crash, and nothing non-finite out
// (status.hpp: invalid_input is rejected before solving; initial_state_violates
// is a note on an accepted game, which is infeasible unless its plan is back
// inside every bound from step 1 on).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Solver::WS& workspace() {
  static Solver::WS ws;
  return ws;
}
Spec& benign() {  // T_adv = 0, reset by every test that uses it
  static Spec spec;
  spec = scenario::oncoming<double, 150>(0);
  return spec;
}

// Nothing the caller reads is NaN: every stats number, and the solution
// (trajectory, controls and gains) whenever has_solution says there is one.
void expect_no_nan(const Solver::WS& ws) {
  EXPECT_TRUE(test::stats_have_no_nan(ws.stats));
  if (!ws.has_solution) return;
  for (int k = 0; k <= K; ++k) ASSERT_TRUE(ws.solution.x[k].allFinite()) << "x step " << k;
  for (int k = 0; k < K; ++k) {
    ASSERT_TRUE(ws.solution.u[k].allFinite()) << "u step " << k;
    ASSERT_TRUE(ws.gain[k].allFinite())
        << "gain step " << k << ", status " << to_string(ws.stats.status);
  }
}

void expect_rejected(const Spec& spec, InputError why) {
  auto& ws = workspace();
  const auto& st = Solver::solve(spec, ws, SolverOptions<double>{});
  EXPECT_EQ(st.status, SolveStatus::invalid_input);
  EXPECT_EQ(st.input_error, why);
  EXPECT_EQ(st.iterations, 0);
  EXPECT_FALSE(ws.has_solution);
  expect_no_nan(ws);
}

TEST(BadInput, NonFiniteInitialStateIsRejected) {
  for (const double bad : {kNaN, kInf, -kInf})
    for (const int entry : {0, 3, 4, 7, 11}) {  // ego p_x, v, phi; other p_y, a
      Spec& spec = benign();
      spec.x0(entry) = bad;
      SCOPED_TRACE(testing::Message() << "x0(" << entry << ") = " << bad);
      expect_rejected(spec, InputError::non_finite_state);
    }
}

// Also after a good solve: the rejection must not leave the old plan
// flagged as a warm start for the new, bad x_0.
TEST(BadInput, RejectionClearsTheWarmStart) {
  auto& ws = workspace();
  Spec& spec = benign();
  Solver::solve(spec, ws, SolverOptions<double>{});
  ASSERT_TRUE(ws.has_solution);
  spec.x0(1) = kNaN;
  const auto& st = Solver::resolve(spec, ws, SolverOptions<double>{});
  EXPECT_EQ(st.status, SolveStatus::invalid_input);
  EXPECT_EQ(st.input_error, InputError::non_finite_state);
  EXPECT_FALSE(ws.has_solution);
}

TEST(BadInput, EmptyOrZeroLengthLaneIsRejected) {
  for (const int player : {0, 1}) {
    SCOPED_TRACE(testing::Message() << "player " << player);
    Spec* spec = &benign();
    spec->lanes[player].count = 0;  // empty
    expect_rejected(*spec, InputError::bad_lane);
    spec = &benign();
    spec->lanes[player].count = 1;  // a single point
    expect_rejected(*spec, InputError::bad_lane);
    spec = &benign();
    spec->lanes[player].points[1] = spec->lanes[player].points[0];  // zero length
    expect_rejected(*spec, InputError::bad_lane);
    spec = &benign();  // a repeated vertex: one zero-length segment among good ones
    auto& lane = spec->lanes[player];
    lane.points[3] = lane.points[1];
    lane.points[2] = lane.points[1];
    lane.points[1] = Eigen::Vector2d(lane.points[0](0), 0.0);
    lane.count = 4;
    expect_rejected(*spec, InputError::bad_lane);
    spec = &benign();
    spec->lanes[player].points[1](1) = kNaN;
    expect_rejected(*spec, InputError::bad_lane);
  }
}

// T_adv < 0 or > T = K dt = 15 s: the window [0, steps_before(T_adv)) does
// not fit [0, K]. T_adv = 0 and T_adv = T are the (valid) edges.
TEST(BadInput, AdversarialTimeOutsideTheHorizonIsRejected) {
  for (const double t_adv : {-0.1, -1.0, -1e-12, kNaN, 15.1, 15.05, 100.0}) {
    SCOPED_TRACE(testing::Message() << "T_adv = " << t_adv);
    expect_rejected(scenario::oncoming<double, 150>(steps_before(t_adv, 0.1)),
                    InputError::bad_window);
  }
  EXPECT_EQ(validate(scenario::oncoming<double, 150>(steps_before(0.0, 0.1))), InputError::none);
  EXPECT_EQ(validate(scenario::oncoming<double, 150>(steps_before(15.0, 0.1))), InputError::none);
  EXPECT_EQ(steps_before(15.0, 0.1), K);
}

TEST(BadInput, BadParametersAreRejected) {
  Spec* spec = &benign();
  spec->dt_s = 0.0;
  expect_rejected(*spec, InputError::bad_parameter);
  spec = &benign();
  spec->terms[0].weight = kNaN;
  expect_rejected(*spec, InputError::bad_parameter);
  spec = &benign();
  spec->rows[0].bound = kInf;
  expect_rejected(*spec, InputError::bad_parameter);
}

// Every other number of the game that the solve divides by, adds to a
// Hessian or indexes with.
TEST(BadInput, EveryNonFiniteOrOutOfRangeGameNumberIsRejected) {
  struct Case {
    const char* what;
    void (*apply)(Spec&);
    InputError why;
  };
  const Case cases[] = {
      {"NaN input weight", [](Spec& g) { g.input_weight(1) = kNaN; }, InputError::bad_parameter},
      {"negative input weight", [](Spec& g) { g.input_weight(2) = -1; }, InputError::bad_parameter},
      {"NaN state regularisation", [](Spec& g) { g.state_regularisation = kNaN; },
       InputError::bad_parameter},
      {"negative state regularisation", [](Spec& g) { g.state_regularisation = -0.5; },
       InputError::bad_parameter},
      // R + regularisation is still positive; a negative damping is not one.
      {"negative control regularisation", [](Spec& g) { g.control_regularisation = -1; },
       InputError::bad_parameter},
      {"Inf control regularisation", [](Spec& g) { g.control_regularisation = kInf; },
       InputError::bad_parameter},
      {"NaN wheelbase", [](Spec& g) { std::get<0>(g.models).wheelbase_m = kNaN; },
       InputError::bad_parameter},
      {"zero wheelbase", [](Spec& g) { std::get<1>(g.models).wheelbase_m = 0; },
       InputError::bad_parameter},
      {"NaN term reference", [](Spec& g) { g.terms[1].ref = kNaN; }, InputError::bad_parameter},
      {"negative term count", [](Spec& g) { g.num_terms = -1; }, InputError::bad_parameter},
      {"term count past the array", [](Spec& g) { g.num_terms = Spec::kMaxTerms + 1; },
       InputError::bad_parameter},
      {"row count past the array", [](Spec& g) { g.num_rows = Spec::kMaxRows + 1; },
       InputError::bad_parameter},
      {"NaN lane x", [](Spec& g) { g.lanes[1].points[0](0) = kNaN; }, InputError::bad_lane},
      {"Inf lane y", [](Spec& g) { g.lanes[0].points[1](1) = kInf; }, InputError::bad_lane},
      // The row is what the solve enforces, the half width what files and
      // the SIL report: they must be one number.
      {"lane row bound unlike the lane's half width",
       [](Spec& g) { g.lanes[0].half_width_m += 0.5; }, InputError::bad_lane},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    Spec& spec = benign();
    c.apply(spec);
    expect_rejected(spec, c.why);
  }
}

// The iteration's settings are checked like the game: a NaN tolerance
// would never pass a test, a zero trust radius never take a step.
TEST(BadInput, BadSolverOptionsAreRejected) {
  struct Case {
    const char* what;
    void (*apply)(SolverOptions<double>&);
  };
  const Case cases[] = {
      {"NaN tol_constraint", [](SolverOptions<double>& o) { o.tol_constraint = kNaN; }},
      {"zero trust radius", [](SolverOptions<double>& o) { o.trust_radius = 0; }},
      {"NaN trust radius", [](SolverOptions<double>& o) { o.trust_radius = kNaN; }},
      {"no inner iteration", [](SolverOptions<double>& o) { o.max_inner_iterations = 0; }},
      {"negative budget", [](SolverOptions<double>& o) { o.max_iterations = -1; }},
      {"mu that does not grow", [](SolverOptions<double>& o) { o.mu_growth = 1; }},
      {"cap below the first mu", [](SolverOptions<double>& o) { o.mu_max = 1; }},
      {"zero tol_x", [](SolverOptions<double>& o) { o.tol_x = 0; }},
      {"step floor above 1", [](SolverOptions<double>& o) { o.polish_step_floor = 2; }},
      {"Inf divergence bound", [](SolverOptions<double>& o) { o.divergence_bound = kInf; }},
  };
  auto& ws = workspace();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    SolverOptions<double> opt;
    c.apply(opt);
    const auto& st = Solver::solve(benign(), ws, opt);
    EXPECT_EQ(st.status, SolveStatus::invalid_input);
    EXPECT_EQ(st.input_error, InputError::bad_parameter);
    EXPECT_FALSE(ws.has_solution);
  }
  EXPECT_EQ(Solver::solve(benign(), ws, SolverOptions<double>{}).status, SolveStatus::converged);
}

// x_0 a little past the ego's speed limit (10 m/s): the note says it
// started outside, and the plan, back inside from step 1, is converged.
TEST(BadInput, StartJustOutsideABoundCanStillConverge) {
  auto& ws = workspace();
  Spec& spec = benign();
  spec.x0(3) = 10.005;  // ego speed, m/s
  const auto& st = Solver::solve(spec, ws, SolverOptions<double>{});
  EXPECT_EQ(st.input_error, InputError::initial_state_violates);
  EXPECT_EQ(st.status, SolveStatus::converged);
  EXPECT_LE(test::plan_violation(spec, ws.solution), SolverOptions<double>().tol_constraint);
}

// Inside the proximity radius at k = 0: the game is accepted (x_0 is a
// measurement, not a mistake) but cannot be won: nobody gets 5 m apart
// in one step, so the plan breaks the row at step 1 and the status is
// infeasible, with the note initial_state_violates.
// Cases: 4.24 m apart (d_prox = 5), same lane 2 m apart, same point.
TEST(BadInput, StartInsideProximityRadiusIsInfeasibleNotAnError) {
  struct Case {
    double ex, ey, ox, oy;
  };
  for (const Case c :
       {Case{1.5, -12, -1.5, -15}, Case{1.5, -12, 1.5, -10}, Case{1.5, -12, 1.5, -12}}) {
    SCOPED_TRACE(testing::Message()
                 << "ego (" << c.ex << ", " << c.ey << "), other (" << c.ox << ", " << c.oy << ")");
    auto& ws = workspace();
    Spec& spec = benign();
    spec.x0(0) = c.ex;
    spec.x0(1) = c.ey;
    spec.x0(6) = c.ox;
    spec.x0(7) = c.oy;
    const auto& st = Solver::solve(spec, ws, SolverOptions<double>{});
    EXPECT_EQ(st.status, SolveStatus::infeasible);
    EXPECT_EQ(st.input_error, InputError::initial_state_violates);
    // The proximity row cannot be met one step on (nobody moves 3 m in
    // 0.1 s), so it is violated in the plan and the reported maximum is at
    // least that. Which row ends worst is rounding: on aarch64, with the LQ
    // step player by player, another row ends worse than proximity.
    const double proximity_m = constraint_value(spec, spec.rows[0], ws.solution.x[1]).value;
    EXPECT_GT(proximity_m, SolverOptions<double>().tol_constraint);
    EXPECT_GE(st.max_violation, proximity_m);
    EXPECT_TRUE(ws.has_solution);
    expect_no_nan(ws);
  }
}

// A start that runs out of the bounded region (|x| <= divergence_bound) at
// once: with the default bound 1e6 a speed of 1e5 m/s leaves it within 100
// steps; with a bound of 10 the ego's p_y = -15 is outside already.
TEST(BadInput, RunawayRolloutReportsDiverged) {
  auto& ws = workspace();
  Spec& spec = benign();
  spec.x0(3) = 1e5;
  const auto& st = Solver::solve(spec, ws, SolverOptions<double>{});
  EXPECT_EQ(st.status, SolveStatus::diverged);
  expect_no_nan(ws);

  SolverOptions<double> tight;
  tight.divergence_bound = 10;
  const auto& st2 = Solver::solve(benign(), ws, tight);
  EXPECT_EQ(st2.status, SolveStatus::diverged);
  expect_no_nan(ws);
}

// Speeds that stay inside the bound but make the LQ problem blow up: the
// status must not claim success, and whatever plan is flagged must be finite.
TEST(BadInput, ExtremeButBoundedSpeedsGiveAnHonestStatus) {
  for (const double v : {1e3, 1e4, 3e4}) {
    SCOPED_TRACE(testing::Message() << "ego speed " << v);
    auto& ws = workspace();
    Spec& spec = benign();
    spec.x0(3) = v;
    const auto& st = Solver::solve(spec, ws, SolverOptions<double>{});
    EXPECT_NE(st.status, SolveStatus::converged);
    EXPECT_NE(st.status, SolveStatus::invalid_input);
    expect_no_nan(ws);
  }
}

// A raised divergence bound lets the rollout accept x ~ 1e100; the first
// backward sweep then overflows. It must not claim success, and no
// non-finite gain may be handed back as a solution (the ego executes the
// feedback law, math.md §7). Fails with the solver of commit 0b1246c:
// status diverged, has_solution true, gain[149] non-finite (the sweep writes
// ws.gain before it finds the overflow, and finish() flags the solution).
TEST(BadInput, OverflowInTheBackwardPassLeavesNoNonFiniteSolution) {
  auto& ws = workspace();
  Spec& spec = benign();
  spec.x0(3) = 1e100;
  SolverOptions<double> loose;
  loose.divergence_bound = 1e300;
  const auto& st = Solver::solve(spec, ws, loose);
  EXPECT_NE(st.status, SolveStatus::converged);
  expect_no_nan(ws);
}

// Polls and expires after n polls (n = 0: at once).
struct PollDeadline {
  int n;
  int polls = 0;
  bool expired() { return ++polls > n; }
};

TEST(Deadline, ExpiredAtOnceReturnsTheStartingIterate) {
  auto& ws = workspace();
  PollDeadline deadline{0};
  const auto& st = Solver::solve(benign(), ws, SolverOptions<double>{}, deadline);
  EXPECT_EQ(st.status, SolveStatus::deadline);
  EXPECT_STREQ(to_string(st.stop), "deadline");
  EXPECT_EQ(st.iterations, 0);
  EXPECT_EQ(deadline.polls, 1);
  ASSERT_TRUE(ws.has_solution);
  EXPECT_TRUE(std::isfinite(st.max_violation));
  expect_no_nan(ws);
}

// Anytime: the deadline is polled at least once per iteration, so expiring
// after n polls leaves at most n iterations; the solver stops at the first
// "expired" (no further polls) and returns a finite best iterate.
TEST(Deadline, ExpiringAfterNPollsStopsWithinNIterations) {
  auto& ws = workspace();
  const auto& full = Solver::solve(benign(), ws, SolverOptions<double>{});
  ASSERT_EQ(full.status, SolveStatus::converged);
  const int needed = full.iterations;
  for (const int n : {1, 2, 3, 5, 10, 20}) {
    SCOPED_TRACE(testing::Message() << "expires after " << n << " polls");
    ASSERT_LT(n, needed);
    PollDeadline deadline{n};
    const auto& st = Solver::solve(benign(), ws, SolverOptions<double>{}, deadline);
    EXPECT_EQ(st.status, SolveStatus::deadline);
    EXPECT_LE(st.iterations, n);
    EXPECT_GE(st.iterations, 1);
    EXPECT_EQ(deadline.polls, n + 1);
    EXPECT_TRUE(std::isfinite(st.max_violation));
    expect_no_nan(ws);
  }
  // A deadline that never comes changes nothing.
  PollDeadline never{1 << 30};
  const auto& st = Solver::solve(benign(), ws, SolverOptions<double>{}, never);
  EXPECT_EQ(st.status, SolveStatus::converged);
  EXPECT_EQ(st.iterations, needed);
}

// A deadline with service(): called every kServiceSteps steps of every
// sweep and rollout (the firmware serves its command ticks there), and the
// solve is the same to the bit as without it.
struct ServicedDeadline {
  long services = 0;
  bool expired() const { return false; }
  void service() { ++services; }
};

TEST(Deadline, ServiceIsCalledInsideIterationsAndChangesNothing) {
  static Solver::WS plain;
  const auto& st0 = Solver::solve(benign(), plain, SolverOptions<double>{});
  ASSERT_EQ(st0.status, SolveStatus::converged);
  auto& ws = workspace();
  ServicedDeadline deadline;
  const auto& st = Solver::solve(benign(), ws, SolverOptions<double>{}, deadline);
  EXPECT_EQ(st.status, st0.status);
  EXPECT_EQ(st.iterations, st0.iterations);
  // At least one sweep of K steps per iteration, plus the rollouts.
  EXPECT_GE(deadline.services, long(st.iterations) * (K / kServiceSteps));
  for (int k = 0; k <= K; ++k) ASSERT_TRUE(ws.solution.x[k] == plain.solution.x[k]) << k;
  for (int k = 0; k < K; ++k) {
    ASSERT_TRUE(ws.solution.u[k] == plain.solution.u[k]) << k;
    ASSERT_TRUE(ws.gain[k] == plain.gain[k]) << k;
  }
}

TEST(Deadline, WarmResolveHonoursTheDeadlineToo) {
  auto& ws = workspace();
  Spec& spec = benign();
  Solver::solve(spec, ws, SolverOptions<double>{});
  spec.x0 = ws.solution.x[1];
  shift_solution(spec, ws, 1);
  PollDeadline deadline{0};
  const auto& st = Solver::resolve(spec, ws, SolverOptions<double>{}, deadline);
  EXPECT_TRUE(st.warm_started);
  EXPECT_EQ(st.status, SolveStatus::deadline);
  EXPECT_EQ(st.iterations, 0);
  ASSERT_TRUE(ws.has_solution);
  EXPECT_TRUE(std::isfinite(st.max_violation));
  expect_no_nan(ws);
}

}  // namespace
}  // namespace vigil::planner
