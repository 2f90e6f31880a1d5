// vigil-starts: one game at one T_adv, solved from a grid of first
// strategies instead of the cold start. The ego brakes at B m/s^2 to a stop
// (0: holds its speed) while steering to a line L m right of its lane's
// centre; everyone else settles (ColdStart::settle). An ILQ game solve
// finds a local equilibrium near where it starts, so a game whose cold
// solve ends `infeasible` may still have a plan from another start; this
// tool looks. Prints numbers; asserts nothing; deterministic.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench_args.hpp"
#include "own_rows.hpp"
#include "planner/control/lane_keeping.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"

namespace {

using namespace vigil::planner;

struct Settings {
  const char* game = "oncoming";
  double t_adv_s = 2.5;
};

// The first strategy: the ego's controls from a lane keeper toward the
// shifted line, the others' from their settling gains; every player's gain
// is its settling gain, so the solver's first rollout is this one.
template <typename Spec, typename WS>
void first_strategy(const Spec& spec, WS& ws, const SolverOptions<double>& opt, double brake_m_s2,
                    double right_m) {
  using P = typename Spec::P;
  control::LaneKeepingGains g;
  g.max_accel_m_s2 = brake_m_s2;
  const double hold_m_s = double(spec.x0(3));
  for (int k = 0; k < P::K; ++k) {
    ws.gain[k].setZero();
    static_for<P::N>([&](auto I) {
      constexpr int i = I, oi = P::state_offset[i], ci = P::control_offset[i];
      using M = typename P::template Model<i>;
      ws.gain[k].template block<M::kControls, M::kStates>(ci, oi) =
          M::settling_gain(opt.settle_rate_per_s);
    });
  }
  auto& x = ws.solution.x;
  auto& u = ws.solution.u;
  x[0] = spec.x0;
  for (int k = 0; k < P::K; ++k) {
    u[k] = -ws.gain[k] * x[k];
    control::LaneError e = control::lane_error(spec.lanes[0], x[k](0), x[k](1), x[k](2));
    e.lateral_m += right_m;
    const control::CarCommand c = control::keep_lane_car(
        e, x[k](3), x[k](4), x[k](5), brake_m_s2 > 0 ? 0.0 : hold_m_s, g);
    u[k](0) = c.steer_rate_rad_s;
    u[k](1) = c.jerk_m_s3;
    joint_step(spec, x[k], u[k], x[k + 1], static_cast<LinearModel<P>*>(nullptr));
  }
  for (auto& row : ws.lambda) row.fill(0.0);
}

template <typename Spec, typename Traj>
double min_separation_m(const Traj& traj) {
  using P = typename Spec::P;
  double best = 1e300;
  for (int k = 0; k <= P::K; ++k)
    for (int i = 1; i < P::N; ++i) {
      const int o = P::state_offset[i];
      best = std::min(best, double(std::hypot(traj.x[k](0) - traj.x[k](o),
                                              traj.x[k](1) - traj.x[k](o + 1))));
    }
  return best;
}

template <typename Spec>
void sweep(Spec (*make)(int), const Settings& s) {
  using Solver = IlqSolver<Spec>;
  static typename Solver::WS ws;  // too large for the stack
  const SolverOptions<double> opt;
  const Spec spec = make(steps_before(s.t_adv_s, double(make(0).dt_s)));
  const auto& cold = Solver::solve(spec, ws, opt);
  std::printf("| cold start | | %s | %d | %.2e | %.2e | %.2f |\n", to_string(cold.status),
              cold.iterations, double(cold.max_violation), ego_own_violation(spec, ws.solution),
              min_separation_m<Spec>(ws.solution));
  for (double brake : {0.0, 1.0, 2.0, 3.0})
    for (double right : {0.0, 1.5, 2.4}) {
      first_strategy(spec, ws, opt, brake, right);
      Solver::reset_penalties(spec, ws, opt);
      ws.has_solution = true;
      const auto& st = Solver::resolve(spec, ws, opt);
      std::printf("| %.0f | %.1f | %s%s | %d | %.2e | %.2e | %.2f |\n", brake, right,
                  to_string(st.status), st.warm_dropped ? " (start dropped)" : "", st.iterations,
                  double(st.max_violation), ego_own_violation(spec, ws.solution),
                  min_separation_m<Spec>(ws.solution));
      std::fflush(stdout);
    }
}

bool parse(int argc, char** argv, Settings& s) {
  for (int a = 1; a < argc; ++a)
    if (game_option(argc, argv, a, s.game, s.t_adv_s) != Option::taken) return false;
  return true;
}

constexpr const char* kUsage =
    "usage: vigil-starts [--scenario oncoming|intersection] [--t-adv S]\n"
    "  0 <= S <= 15 s\n";

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  const bool parsed = parse(argc, argv, s);
  if (const int rc = usage_exit(argc, argv, parsed, kUsage); rc >= 0) return rc;
  std::printf("vigil-starts: %s, T_adv %.1f s, K = 150\n\n", s.game, s.t_adv_s);
  std::printf(
      "| ego brakes at (m/s^2) | to a line right of its lane by (m) | status | iterations | max "
      "violation | ego's own rows | min separation (m) |\n|---|---|---|---|---|---|---|\n");
  if (std::strcmp(s.game, "oncoming") == 0)
    sweep(&scenario::oncoming<double, 150>, s);
  else
    sweep(&scenario::intersection<double, 150>, s);
  return 0;
}
