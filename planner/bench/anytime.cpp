// vigil-anytime: the warm re-solve that vigil-bench times (the plan shifted
// one step, x_0 moved to its x_1, the scenario's relative window), stopped
// after a budget of iterations as a deadline would stop it, against the
// same re-solve run to its end. What a deadline-bound loop executes is the
// ego's first steps, so the table compares those. Prints numbers; asserts
// nothing; deterministic apart from the times.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench_args.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"

namespace {

using namespace vigil::planner;

constexpr int kMaxBudgets = 16;
constexpr int kLookAheadSteps = 10;  // the first second at dt = 0.1 s

struct Settings {
  const char* game = "intersection";
  double t_adv_s = 0.5;
  int budgets[kMaxBudgets] = {1, 2, 5, 10, 14, 20, 40, 80};
  int num_budgets = 8;
};

// The ego's largest differences between two plans over the look-ahead.
struct EgoGap {
  double position_m = 0, steer_rad = 0, speed_m_s = 0;  // states, steps 0..10
  double steer_rate_rad_s = 0, jerk_m_s3 = 0;           // the first control
};

// The ego is player 0, a bicycle6 car: controls (steer rate, jerk).
template <typename P, typename Traj>
EgoGap ego_gap(const Traj& a, const Traj& b) {
  constexpr int steer = P::steering_index[0];
  EgoGap g;
  for (int k = 0; k <= kLookAheadSteps; ++k) {
    const auto &xa = a.x[k], &xb = b.x[k];
    g.position_m = std::max(g.position_m, double(std::hypot(xa(kPx) - xb(kPx), xa(kPy) - xb(kPy))));
    g.steer_rad = std::max(g.steer_rad, double(std::abs(xa(steer) - xb(steer))));
    g.speed_m_s = std::max(g.speed_m_s, double(std::abs(xa(kSpeed) - xb(kSpeed))));
  }
  g.steer_rate_rad_s = std::abs(double(a.u[0](0) - b.u[0](0)));
  g.jerk_m_s3 = std::abs(double(a.u[0](1) - b.u[0](1)));
  return g;
}

void print_row(const char* label, const char* status, int iterations, double violation, double ms,
               const EgoGap& g) {
  std::printf("| %s | %s | %d | %.2e | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", label, status,
              iterations, violation, ms, g.position_m, g.steer_rad, g.speed_m_s, g.steer_rate_rad_s,
              g.jerk_m_s3);
}

template <typename Spec>
void run(Spec (*make)(int), const Settings& s) {
  using Solver = IlqSolver<Spec>;
  static typename Solver::WS shifted, full, cut;  // too large for the stack
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  Spec spec = make(steps_before(s.t_adv_s, double(make(0).dt_s)));
  const auto& cold = Solver::solve(spec, shifted, opt);
  std::printf("cold solve: %s, %d iterations, max violation %.2e\n", to_string(cold.status),
              cold.iterations, double(cold.max_violation));
  spec.x0 = shifted.solution.x[1];
  shift_solution(spec, shifted, 1);

  full = shifted;
  const auto t0 = std::chrono::steady_clock::now();
  const auto& ref = Solver::resolve(spec, full, opt);
  const double ref_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("warm re-solve to its end: %s, %d iterations, max violation %.2e, %.2f ms\n\n",
              to_string(ref.status), ref.iterations, double(ref.max_violation), ref_ms);
  std::printf(
      "| iteration budget | status | iterations | max violation | ms | ego position (m) | ego "
      "steering angle (rad) | ego speed (m/s) | first steer rate (rad/s) | first jerk (m/s^3) |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
  using Rows = std::array<double, Spec::kMaxRows>;
  const double shifted_violation =
      double(max_violation(spec, shifted.solution, 1, static_cast<Rows*>(nullptr)).max);
  print_row("none (the shifted plan)", "-", 0, shifted_violation, 0.0,
            ego_gap<typename Spec::P>(shifted.solution, full.solution));
  for (int b = 0; b < s.num_budgets; ++b) {
    cut = shifted;
    SolverOptions<double> limited = opt;
    limited.max_iterations = s.budgets[b];
    const auto start = std::chrono::steady_clock::now();
    const auto& st = Solver::resolve(spec, cut, limited);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    char label[16];
    std::snprintf(label, sizeof label, "%d", s.budgets[b]);
    print_row(label, to_string(st.status), st.iterations, double(st.max_violation), ms,
              ego_gap<typename Spec::P>(cut.solution, full.solution));
  }
}

// "2,5,10" into budgets >= 1, at most kMaxBudgets of them.
bool parse_budgets(const char* text, Settings& s) {
  s.num_budgets = 0;
  while (*text != '\0') {
    char* end = nullptr;
    const long b = std::strtol(text, &end, 10);
    if (end == text || b < 1 || b > 100000 || s.num_budgets == kMaxBudgets) return false;
    s.budgets[s.num_budgets++] = int(b);
    if (*end == ',')
      ++end;
    else if (*end != '\0')
      return false;
    text = end;
  }
  return s.num_budgets > 0;
}

bool parse(int argc, char** argv, Settings& s) {
  for (int a = 1; a < argc; ++a) {
    const bool has_value = a + 1 < argc;
    const Option shared = game_option(argc, argv, a, s.game, s.t_adv_s);
    if (shared == Option::bad) return false;
    if (shared == Option::taken) continue;
    if (std::strcmp(argv[a], "--budgets") == 0 && has_value) {
      if (!parse_budgets(argv[++a], s)) return false;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  char usage[256];
  std::snprintf(usage, sizeof usage,
                "usage: vigil-anytime [--scenario oncoming|intersection] [--t-adv S] "
                "[--budgets N,N,...]\n"
                "  0 <= S <= 15 s; each N >= 1 iterations, at most %d of them\n",
                kMaxBudgets);
  const bool parsed = parse(argc, argv, s);
  if (const int rc = usage_exit(argc, argv, parsed, usage); rc >= 0) return rc;
  std::printf(
      "vigil-anytime: %s, T_adv %.1f s, K = 150; differences to the re-solve run to its end, "
      "the ego over its first %d steps\n",
      s.game, s.t_adv_s, kLookAheadSteps);
  if (std::strcmp(s.game, "oncoming") == 0)
    run(&scenario::oncoming<double, 150>, s);
  else
    run(&scenario::intersection<double, 150>, s);
  return 0;
}
