// vigil-continuation: where along T_adv a game stops having a plan the
// solver can find. Walks T_adv up in fixed steps from the scenario's exact
// start; each point is solved cold and also warm from the previous point's
// solution (same x_0, multipliers and penalties carried), so a boundary the
// cold solves miss by a bad start shows up as a warm point that still
// converges. Prints numbers; asserts nothing; deterministic.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "own_rows.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"

namespace {

using namespace vigil::planner;

struct Settings {
  const char* game = "oncoming";
  double from_s = 0.0, to_s = 2.5, step_s = 0.1;
};

template <typename Stats, typename Spec, typename WS>
void print_solve(const Stats& st, const Spec& spec, const WS& ws) {
  std::printf(" %s | %d | %.2e | %.2e |", to_string(st.status), st.iterations,
              double(st.max_violation), ego_own_violation(spec, ws.solution));
}

template <typename Spec>
void walk(Spec (*make)(int), const Settings& s) {
  using Solver = IlqSolver<Spec>;
  static typename Solver::WS warm, cold;  // too large for the stack
  const SolverOptions<double> opt;
  const double dt_s = double(make(0).dt_s);
  const int first = steps_before(s.from_s, dt_s), stride = steps_before(s.step_s, dt_s);
  const int last = steps_before(s.to_s, dt_s);
  for (int steps = first; steps <= last; steps += stride) {
    const Spec spec = make(steps);
    std::printf("| %.1f |", steps * dt_s);
    print_solve(Solver::solve(spec, cold, opt), spec, cold);
    if (steps == first) {
      warm = cold;
      std::printf(" (starts from the cold solve) | | | |\n");
      continue;
    }
    print_solve(Solver::resolve(spec, warm, opt), spec, warm);
    std::printf("\n");
    std::fflush(stdout);
  }
}

bool parse_seconds(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return *end == '\0' && out >= 0.0;
}

bool parse(int argc, char** argv, Settings& s) {
  for (int a = 1; a < argc; ++a) {
    const bool has_value = a + 1 < argc;
    if (std::strcmp(argv[a], "--scenario") == 0 && has_value) {
      s.game = argv[++a];
      if (std::strcmp(s.game, "oncoming") != 0 && std::strcmp(s.game, "intersection") != 0)
        return false;
    } else if (std::strcmp(argv[a], "--from") == 0 && has_value) {
      if (!parse_seconds(argv[++a], s.from_s)) return false;
    } else if (std::strcmp(argv[a], "--to") == 0 && has_value) {
      if (!parse_seconds(argv[++a], s.to_s)) return false;
    } else if (std::strcmp(argv[a], "--step") == 0 && has_value) {
      if (!parse_seconds(argv[++a], s.step_s)) return false;
    } else {
      return false;
    }
  }
  // The horizon is 15 s; a step must move the window by at least one 0.1 s step.
  return s.step_s >= 0.1 && s.from_s <= s.to_s && s.to_s <= 15.0;
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  if (!parse(argc, argv, s)) {
    std::fprintf(stderr,
                 "usage: vigil-continuation [--scenario oncoming|intersection] [--from S] [--to S] "
                 "[--step S]\n  0 <= from <= to <= 15 s, step >= 0.1 s\n");
    return 2;
  }
  std::printf("vigil-continuation: %s, T_adv %.1f to %.1f s in steps of %.1f s, K = 150\n\n",
              s.game, s.from_s, s.to_s, s.step_s);
  std::printf(
      "| T_adv (s) | cold | iterations | max violation | ego's own rows | warm from the "
      "previous T_adv | iterations | max violation | ego's own rows |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  if (std::strcmp(s.game, "oncoming") == 0)
    walk(&scenario::oncoming<double, 150>, s);
  else
    walk(&scenario::intersection<double, 150>, s);
  return 0;
}
