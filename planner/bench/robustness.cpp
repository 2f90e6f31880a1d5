// vigil-robustness: how the solver fares away from the scenarios' exact
// starts, where the sweep tests pin it. For each game point: cold solves
// from x_0 with measurement noise on the ego, and a receding horizon whose
// every cycle starts from the last plan's x_1 plus noise (warm after a
// converged solve, cold otherwise, as the firmware loop restarts). Prints
// numbers; asserts nothing. Seeded: the same arguments print the same table.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "bench_args.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"

namespace {

using namespace vigil::planner;

struct Settings {
  double noise_m = 0.05;  // sigma on p_x, p_y (m) and v (m/s); twice it on a (m/s^2)
  int cold_runs = 10;
  int cycles = 20;
  unsigned seed = 11;
};

struct Tally {
  int runs = 0, converged = 0, feasible = 0;
  long iterations = 0;
  void add(SolveStatus status, double violation, int its, double tol) {
    ++runs;
    converged += status == SolveStatus::converged;
    feasible += violation <= tol;
    iterations += its;
  }
};

template <typename State>
void perturb(State& x, double sigma, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, sigma);
  x(0) += n(rng);
  x(1) += n(rng);
  x(3) += n(rng);
  x(5) += 2.0 * n(rng);
}

void print_row(const char* game, double t_adv_s, const char* part, const Tally& t) {
  std::printf("| %s | %.1f | %s | %d | %d | %d | %.0f |\n", game, t_adv_s, part, t.runs,
              t.converged, t.feasible, double(t.iterations) / (t.runs > 0 ? t.runs : 1));
}

template <typename Spec>
void run_point(const char* game, Spec (*make)(int), double t_adv_s, const Settings& s) {
  using Solver = IlqSolver<Spec>;
  static typename Solver::WS ws;  // too large for the stack
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  std::mt19937 rng(s.seed);
  const double dt_s = double(make(0).dt_s);
  const Spec nominal = make(steps_before(t_adv_s, dt_s));

  Tally cold;
  for (int r = 0; r < s.cold_runs; ++r) {
    Spec spec = nominal;
    perturb(spec.x0, s.noise_m, rng);
    const auto& st = Solver::solve(spec, ws, opt);
    cold.add(st.status, double(st.max_violation), st.iterations, double(opt.tol_constraint));
  }

  Tally horizon;
  Spec spec = nominal;
  Solver::solve(spec, ws, opt);
  for (int c = 0; c < s.cycles; ++c) {
    const bool warm = ws.stats.status == SolveStatus::converged;
    spec.x0 = ws.solution.x[1];
    perturb(spec.x0, s.noise_m, rng);
    shift_solution(spec, ws, 1);
    const auto& st = warm ? Solver::resolve(spec, ws, opt) : Solver::solve(spec, ws, opt);
    horizon.add(st.status, double(st.max_violation), st.iterations, double(opt.tol_constraint));
  }
  print_row(game, t_adv_s, "cold, noisy x_0", cold);
  print_row(game, t_adv_s, "receding horizon", horizon);
  std::fflush(stdout);
}

bool parse(int argc, char** argv, Settings& s) {
  for (int a = 1; a < argc; ++a) {
    const bool has_value = a + 1 < argc;
    char* end = nullptr;
    if (std::strcmp(argv[a], "--noise-m") == 0 && has_value) {
      s.noise_m = std::strtod(argv[++a], &end);
      if (*end != '\0' || !(s.noise_m >= 0.0)) return false;
    } else if (std::strcmp(argv[a], "--cold") == 0 && has_value) {
      s.cold_runs = int(std::strtol(argv[++a], &end, 10));
      if (*end != '\0' || s.cold_runs < 0) return false;
    } else if (std::strcmp(argv[a], "--cycles") == 0 && has_value) {
      s.cycles = int(std::strtol(argv[++a], &end, 10));
      if (*end != '\0' || s.cycles < 0) return false;
    } else if (std::strcmp(argv[a], "--seed") == 0 && has_value) {
      const char* text = argv[++a];
      s.seed = unsigned(std::strtoul(text, &end, 10));
      // strtoul takes "-1" as 4294967295: a seed is a count, written unsigned.
      if (*end != '\0' || end == text || *text == '-' || *text == '+') return false;
    } else {
      return false;
    }
  }
  return true;
}

constexpr const char* kUsage =
    "usage: vigil-robustness [--noise-m SIGMA] [--cold N] [--cycles N] [--seed S]\n"
    "  SIGMA >= 0 (m, m/s; 2 SIGMA m/s^2 on the acceleration), N >= 0, S a whole number\n"
    "  >= 0 (default 11): the same arguments print the same table\n";

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  const bool parsed = parse(argc, argv, s);
  if (const int rc = usage_exit(argc, argv, parsed, kUsage); rc >= 0) return rc;
  std::printf(
      "vigil-robustness: noise %.3f m, %d cold solves and %d cycles per point, seed %u, "
      "K = 150\n\n",
      s.noise_m, s.cold_runs, s.cycles, s.seed);
  std::printf(
      "| game | T_adv (s) | solves | runs | converged | max violation <= tol | mean iterations "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (double t : {0.0, 1.0}) run_point("oncoming", &scenario::oncoming<double, 150>, t, s);
  for (double t : {0.0, 0.5, 1.0})
    run_point("intersection", &scenario::intersection<double, 150>, t, s);
  return 0;
}
