// vigil-continuation: where along T_adv a game stops having a plan the
// solver can find. Walks T_adv up in fixed steps from the scenario's exact
// start; each point is solved cold and also warm from the previous point's
// solution (same x_0, multipliers and penalties carried), so a boundary the
// cold solves miss by a bad start shows up as a warm point that still
// converges. With --walk adversarial-weight it holds T_adv and walks up the
// weight of the non-ego players' adversarial terms instead, from a game
// that is easy (weight 0: nobody is pulled toward the ego) to the
// scenario's. Prints numbers; asserts nothing; deterministic.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench_args.hpp"
#include "own_rows.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"

namespace {

using namespace vigil::planner;

struct Settings {
  const char* game = "oncoming";
  bool weight_walk = false;
  bool from_given = false, to_given = false, step_given = false;
  double from = 0.0, to = 2.5, step = 0.1;  // s, or the weight in a weight walk
  double t_adv_s = 2.5;                     // held in a weight walk
  // After a warm point that ended infeasible, start the next one's
  // multipliers and penalties afresh (keeping its plan): carried, their
  // capped penalties end the next solve at once, and every later point
  // repeats the same plan.
  bool restart = false;
};

template <typename Stats, typename Spec, typename WS>
void print_solve(const Stats& st, const Spec& spec, const WS& ws) {
  std::printf(" %s | %d | %.2e | %.2e |", to_string(st.status), st.iterations,
              double(st.max_violation), ego_own_violation(spec, ws.solution));
}

// Point p of the walk: its game, and its label (T_adv in s, or the weight).
// T_adv moves in whole steps, as the planner counts it.
template <typename Spec>
Spec point(Spec (*make)(int), const Settings& s, int p, double& label) {
  const double dt_s = double(make(0).dt_s);
  if (!s.weight_walk) {
    const int steps = steps_before(s.from, dt_s) + p * steps_before(s.step, dt_s);
    label = steps * dt_s;
    return make(steps);
  }
  label = s.from + p * s.step;
  Spec spec = make(steps_before(s.t_adv_s, dt_s));
  for (int t = 0; t < spec.num_terms; ++t)
    if (spec.terms[t].kind == TermKind::adversarial) spec.terms[t].weight = label;
  return spec;
}

template <typename Spec>
int point_count(Spec (*make)(int), const Settings& s) {
  if (s.weight_walk) return int(std::floor((s.to - s.from) / s.step + 1e-9)) + 1;
  const double dt_s = double(make(0).dt_s);
  return (steps_before(s.to, dt_s) - steps_before(s.from, dt_s)) / steps_before(s.step, dt_s) + 1;
}

template <typename Spec>
void walk(Spec (*make)(int), const Settings& s) {
  using Solver = IlqSolver<Spec>;
  static typename Solver::WS warm, cold;  // too large for the stack
  const SolverOptions<double> opt = scenario::solver_options<Spec>();
  const int points = point_count(make, s);
  for (int p = 0; p < points; ++p) {
    double label = 0;
    const Spec spec = point(make, s, p, label);
    std::printf("| %.1f |", label);
    print_solve(Solver::solve(spec, cold, opt), spec, cold);
    if (p == 0) {
      warm = cold;
      std::printf(" (starts from the cold solve) | | | |\n");
      continue;
    }
    if (s.restart && warm.stats.status == SolveStatus::infeasible) {
      for (auto& row : warm.lambda) row.fill(0.0);
      Solver::reset_penalties(spec, warm, opt);
    }
    print_solve(Solver::resolve(spec, warm, opt), spec, warm);
    std::printf("\n");
    std::fflush(stdout);
  }
}

bool parse(int argc, char** argv, Settings& s) {
  for (int a = 1; a < argc; ++a) {
    const bool has_value = a + 1 < argc;
    const Option shared = game_option(argc, argv, a, s.game, s.t_adv_s);
    if (shared == Option::bad) return false;
    if (shared == Option::taken) continue;
    if (std::strcmp(argv[a], "--walk") == 0 && has_value) {
      const char* what = argv[++a];
      if (std::strcmp(what, "adversarial-weight") == 0)
        s.weight_walk = true;
      else if (std::strcmp(what, "t-adv") != 0)
        return false;
    } else if (std::strcmp(argv[a], "--from") == 0 && has_value) {
      if (!parse_nonnegative(argv[++a], s.from)) return false;
      s.from_given = true;
    } else if (std::strcmp(argv[a], "--to") == 0 && has_value) {
      if (!parse_nonnegative(argv[++a], s.to)) return false;
      s.to_given = true;
    } else if (std::strcmp(argv[a], "--step") == 0 && has_value) {
      if (!parse_nonnegative(argv[++a], s.step)) return false;
      s.step_given = true;
    } else if (std::strcmp(argv[a], "--restart") == 0) {
      s.restart = true;
    } else {
      return false;
    }
  }
  if (s.weight_walk) {  // defaults: from nobody pulled to the scenarios' 100
    if (!s.to_given) s.to = 100.0;
    if (!s.step_given) s.step = 2.5;
    return s.step > 0.0 && s.from <= s.to;
  }
  // The horizon is 15 s; a step must move the window by at least one 0.1 s step.
  return s.step >= 0.1 && s.from <= s.to && s.to <= kHorizonS;
}

constexpr const char* kUsage =
    "usage: vigil-continuation [--scenario oncoming|intersection] [--walk "
    "t-adv|adversarial-weight]\n"
    "                          [--t-adv S] [--from X] [--to X] [--step X] [--restart]\n"
    "  T_adv walk (default): 0 <= from <= to <= 15 s, step >= 0.1 s\n"
    "  weight walk: T_adv held at --t-adv (2.5 s), 0 <= from <= to (100), step > 0 (2.5)\n";

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  const bool parsed = parse(argc, argv, s);
  if (const int rc = usage_exit(argc, argv, parsed, kUsage); rc >= 0) return rc;
  if (s.weight_walk)
    std::printf("vigil-continuation: %s, T_adv %.1f s, adversarial weight %.1f to %.1f in steps of "
                "%.1f, K = 150%s\n\n",
                s.game, s.t_adv_s, s.from, s.to, s.step, s.restart ? ", restarts" : "");
  else
    std::printf("vigil-continuation: %s, T_adv %.1f to %.1f s in steps of %.1f s, K = 150%s\n\n",
                s.game, s.from, s.to, s.step, s.restart ? ", restarts" : "");
  std::printf(
      "| %s | cold | iterations | max violation | ego's own rows | warm from the "
      "previous point | iterations | max violation | ego's own rows |\n",
      s.weight_walk ? "adversarial weight" : "T_adv (s)");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  if (std::strcmp(s.game, "oncoming") == 0)
    walk(&scenario::oncoming<double, 150>, s);
  else
    walk(&scenario::intersection<double, 150>, s);
  return 0;
}
