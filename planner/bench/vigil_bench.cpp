// vigil-bench: cold solves, warm re-solves and the LQ backward pass of the
// built-in games (Release, one thread). Prints numbers; asserts nothing.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>

#include "lq_flops.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/merge.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"

namespace {

using namespace vigil::planner;

template <typename Spec>
struct Game {
  using Solver = IlqSolver<Spec>;
  static inline typename Solver::WS ws;
  static inline typename Solver::WS warm;  // solved once, copied before each re-solve
  static inline Spec spec;
};

template <typename Spec>
void report(benchmark::State& state, int iterations_total, const SolveStats<double, Spec::N>& st) {
  const double runs = double(state.iterations());
  state.counters["iterations"] = double(iterations_total) / runs;
  state.counters["time_per_iteration"] = benchmark::Counter(
      double(iterations_total), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["status_converged"] = st.status == SolveStatus::converged ? 1 : 0;
  state.counters["max_violation"] = double(st.max_violation);
}

template <typename Spec>
void cold(benchmark::State& state, Spec (*make)(int), double t_adv_s) {
  using G = Game<Spec>;
  G::spec = make(steps_before(t_adv_s, 0.1));
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  int its = 0;
  for (auto _ : state) {
    const auto& st = G::Solver::solve(G::spec, G::ws, opt);
    its += st.iterations;
    benchmark::DoNotOptimize(G::ws.solution.x[Spec::P::K](0));
  }
  report<Spec>(state, its, G::ws.stats);
}

// One receding-horizon step: the plan of the previous cycle shifted by one
// step, x_0 moved to where the plan said the game would be, re-solved. With
// the scenarios' relative windows the re-solve is a new game (one more step
// is adversarial than in the shifted plan); with absolute ones the window
// slides with the plan and the re-solve is the old game's subgame.
template <typename Spec>
void warm(benchmark::State& state, Spec (*make)(int), double t_adv_s,
          WindowAnchor anchor = WindowAnchor::relative) {
  using G = Game<Spec>;
  G::spec = make(steps_before(t_adv_s, 0.1));
  G::spec.anchor = anchor;
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  G::Solver::solve(G::spec, G::warm, opt);
  Spec shifted = G::spec;
  shifted.x0 = G::warm.solution.x[1];
  shift_solution(shifted, G::warm, 1);
  int its = 0;
  for (auto _ : state) {
    state.PauseTiming();
    G::ws = G::warm;
    state.ResumeTiming();
    const auto& st = G::Solver::resolve(shifted, G::ws, opt);
    its += st.iterations;
    benchmark::DoNotOptimize(G::ws.solution.x[Spec::P::K](0));
  }
  report<Spec>(state, its, G::ws.stats);
}

// The loop's re-solves: from the cold plan, kReceding receding re-solves in
// a row, each from the last one's plan shifted by one step (as the warm
// row's one, and as the firmware does with the relative window). Each is
// timed alone; the counters give their median time and iterations, which
// the single warm row above cannot: its one re-solve is the first after a
// cold solve.
constexpr int kReceding = 50;

template <typename Spec>
void receding(benchmark::State& state, Spec (*make)(int), double t_adv_s) {
  using G = Game<Spec>;
  G::spec = make(steps_before(t_adv_s, 0.1));
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  G::Solver::solve(G::spec, G::warm, opt);
  std::array<double, kReceding> ms{};
  std::array<int, kReceding> its{};
  int converged = 0;
  for (auto _ : state) {
    state.PauseTiming();
    G::ws = G::warm;
    Spec spec = G::spec;
    converged = 0;
    state.ResumeTiming();
    for (int r = 0; r < kReceding; ++r) {
      spec.x0 = G::ws.solution.x[1];
      shift_solution(spec, G::ws, 1);
      const auto t0 = std::chrono::steady_clock::now();
      const auto& st = G::Solver::resolve(spec, G::ws, opt);
      ms[r] =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      its[r] = st.iterations;
      converged += st.status == SolveStatus::converged;
    }
  }
  std::sort(ms.begin(), ms.end());
  std::sort(its.begin(), its.end());
  state.counters["median_resolve_ms"] = ms[kReceding / 2];
  state.counters["median_iterations"] = its[kReceding / 2];
  state.counters["max_iterations"] = its[kReceding - 1];
  state.counters["converged"] = converged;
}

// The LQ feedback Nash recursion alone over the K steps of a solved game's
// linearisation: achieved GFLOP/s of the backward pass.
template <typename Spec>
void backward(benchmark::State& state, Spec (*make)(int), double t_adv_s) {
  using G = Game<Spec>;
  using P = typename Spec::P;
  constexpr int K = P::K;
  G::spec = make(steps_before(t_adv_s, 0.1));
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  G::Solver::solve(G::spec, G::ws, opt);
  static std::array<LinearModel<P>, K> lin;
  static std::array<QuadraticModel<P>, K + 1> quad;
  typename P::State xn;
  for (int k = 0; k < K; ++k) {
    joint_step(G::spec, G::ws.solution.x[k], G::ws.solution.u[k], xn, &lin[k]);
    quadraticise(G::spec, k, G::ws.solution.x[k], &G::ws.solution.u[k], &G::ws.lambda[k], &G::ws.mu,
                 Order::hessian, quad[k]);
  }
  quadraticise(G::spec, K, G::ws.solution.x[K], static_cast<const typename P::Control*>(nullptr),
               &G::ws.lambda[K], &G::ws.mu, Order::hessian, quad[K]);
  static ValueFunctions<P> V;
  static std::array<Gain<P>, K> gain;
  static std::array<typename P::Control, K> alpha;
  int decoupled = 0, grouped = 0;
  double flops = 0;
  for (auto _ : state) {
    for (int i = 0; i < P::N; ++i) {
      V.Z[i] = quad[K].Q[i];
      V.zeta[i] = quad[K].l[i];
    }
    decoupled = grouped = 0;
    flops = 0;
    unsigned joint = (1u << P::N) - 1;  // passed on from step to step, as the solver does
    for (int k = K - 1; k >= 0; --k) {
      joint = lq_feedback_nash_step(lin[k], quad[k], V, gain[k], alpha[k], joint).joint;
      decoupled += joint == 0;
      grouped += joint != 0 && joint != (1u << P::N) - 1;
      flops += vigil::bench::lq_step_flops<P>(joint);
    }
    benchmark::DoNotOptimize(gain[0](0, 0));
  }
  state.counters["decoupled_steps"] = decoupled;
  state.counters["grouped_steps"] = grouped;
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops * 1e-9 * double(state.iterations()), benchmark::Counter::kIsRate);
}

using namespace vigil::planner::scenario;

#define VIGIL_BENCH_GAME(name, make, t_adv)                                  \
  BENCHMARK_CAPTURE(cold, name, make, t_adv)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(warm, name, make, t_adv)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(backward, name, make, t_adv)->Unit(benchmark::kMillisecond);

// The absolute-window re-solve, where the window is not empty.
#define VIGIL_BENCH_WARM_ABSOLUTE(name, make, t_adv)                            \
  BENCHMARK_CAPTURE(warm, name##_absolute, make, t_adv, WindowAnchor::absolute) \
      ->Unit(benchmark::kMillisecond);

#define VIGIL_BENCH_RECEDING(name, make, t_adv) \
  BENCHMARK_CAPTURE(receding, name, make, t_adv)->Unit(benchmark::kMillisecond)->Iterations(1);

// Each game at the first point of its sweep (where every game converges) and
// at a middle one (scenarios.md).
VIGIL_BENCH_GAME(oncoming_K100_tadv0, (&oncoming<double, 100>), 0.0)
VIGIL_BENCH_GAME(oncoming_K150_tadv0, (&oncoming<double, 150>), 0.0)
VIGIL_BENCH_GAME(oncoming_K100_tadv2p5, (&oncoming<double, 100>), 2.5)
VIGIL_BENCH_GAME(oncoming_K150_tadv2p5, (&oncoming<double, 150>), 2.5)
VIGIL_BENCH_GAME(intersection_K100_tadv0, (&intersection<double, 100>), 0.0)
VIGIL_BENCH_GAME(intersection_K150_tadv0, (&intersection<double, 150>), 0.0)
VIGIL_BENCH_GAME(intersection_K100_tadv0p5, (&intersection<double, 100>), 0.5)
VIGIL_BENCH_GAME(intersection_K150_tadv0p5, (&intersection<double, 150>), 0.5)
VIGIL_BENCH_GAME(merge_K100_tadv1, (&merge<double, 100>), 1.0)
VIGIL_BENCH_GAME(merge_K150_tadv1, (&merge<double, 150>), 1.0)
VIGIL_BENCH_WARM_ABSOLUTE(oncoming_K150_tadv2p5, (&oncoming<double, 150>), 2.5)
VIGIL_BENCH_WARM_ABSOLUTE(intersection_K100_tadv0p5, (&intersection<double, 100>), 0.5)
VIGIL_BENCH_WARM_ABSOLUTE(intersection_K150_tadv0p5, (&intersection<double, 150>), 0.5)
VIGIL_BENCH_WARM_ABSOLUTE(merge_K150_tadv1, (&merge<double, 150>), 1.0)
VIGIL_BENCH_RECEDING(oncoming_K150_tadv0, (&oncoming<double, 150>), 0.0)
VIGIL_BENCH_RECEDING(intersection_K150_tadv0, (&intersection<double, 150>), 0.0)
VIGIL_BENCH_RECEDING(intersection_K150_tadv0p5, (&intersection<double, 150>), 0.5)
VIGIL_BENCH_RECEDING(intersection_K150_tadv1, (&intersection<double, 150>), 1.0)

}  // namespace

BENCHMARK_MAIN();
