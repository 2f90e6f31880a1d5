#pragma once
// One vigil-solve run for one compiled (scenario, K): build the game (the
// built-in one or from a scenario file), solve it (cold or from a
// warm-start file) and write the solution file.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/scenarios/scenario_building.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "scenario_file.hpp"
#include "solution_file.hpp"
#include "solve_args.hpp"

namespace vigil::tools {

// `file`, when given, replaces the built-in `make` (and must outlive the solve:
// the game's names point into it).
template <typename Spec>
int solve_and_write(const SolveArgs& args, Spec (*make)(int adversarial_steps),
                    const Scenario* file = nullptr) {
  using Solver = planner::IlqSolver<Spec>;
  using Scalar = typename Spec::Scalar;
  // Static: the workspace of the larger games does not fit a thread's stack.
  static typename Solver::WS ws;
  static Spec spec;
  if (file) {
    const std::string why = to_game_spec(*file, args.t_adv_s, spec);
    if (!why.empty()) {
      std::fprintf(stderr, "vigil-solve: scenario file %s: %s\n", args.scenario_file.c_str(),
                   why.c_str());
      return 2;
    }
  } else {
    spec = make(0);
    planner::scenario::set_adversarial_steps(
        spec, planner::steps_before(Scalar(args.t_adv_s), spec.dt_s));
  }

  planner::SolverOptions<Scalar> opt = planner::scenario::solver_options<Spec>();
  if (args.max_iterations > 0) opt.max_iterations = args.max_iterations;
  if (args.tol_x > 0) opt.tol_x = Scalar(args.tol_x);
  if (args.polish_step_floor > 0) opt.polish_step_floor = Scalar(args.polish_step_floor);
  if (args.cold_start) opt.cold_start = *args.cold_start;

  if (!args.warm_start.empty()) {
    std::ifstream in(args.warm_start);
    if (!in) {
      std::fprintf(stderr, "vigil-solve: cannot open warm-start file %s\n",
                   args.warm_start.c_str());
      return 2;
    }
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) {
      std::fprintf(stderr, "vigil-solve: %s is not valid JSON\n", args.warm_start.c_str());
      return 2;
    }
    const std::string why = load_warm_start<Spec>(j, args.scenario.c_str(), spec, ws);
    if (!why.empty()) {
      std::fprintf(stderr, "vigil-solve: warm-start file %s: %s\n", args.warm_start.c_str(),
                   why.c_str());
      return 2;
    }
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto& st =
      args.warm_start.empty() ? Solver::solve(spec, ws, opt) : Solver::resolve(spec, ws, opt);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  if (st.status == planner::SolveStatus::invalid_input) {
    std::fprintf(
        stderr, "vigil-solve: the game was rejected: %s%s\n", planner::to_string(st.input_error),
        st.input_error == planner::InputError::bad_window ? " (--t-adv must lie in [0, steps * dt])"
                                                          : "");
    return 2;
  }
  const nlohmann::json j = solution_json(args.scenario.c_str(), args.t_adv_s, spec, ws, st, ms);
  std::ofstream out(args.out);
  if (!out) {
    std::fprintf(stderr, "vigil-solve: cannot write %s\n", args.out.c_str());
    return 2;
  }
  out << j.dump(1) << '\n';
  out.close();
  if (!out) {
    std::fprintf(stderr, "vigil-solve: writing %s failed\n", args.out.c_str());
    return 2;
  }
  // What ended the solve, where the status alone does not say it.
  const std::string status = j["status"].get<std::string>();
  const std::string stop = planner::to_string(st.stop);
  const std::string outcome = stop == status ? status : status + " (stop: " + stop + ")";
  std::printf(
      "%s t_adv=%.2f s K=%d: %s, %d iterations (%d outer, %d backtracks), max violation %.3g, %.1f "
      "ms\n",
      args.scenario.c_str(), args.t_adv_s, Spec::P::K, outcome.c_str(), st.iterations,
      st.outer_iterations, st.backtracks, double(st.max_violation), ms);
  return 0;
}

int solve_oncoming(const SolveArgs& args, const Scenario* file = nullptr);
int solve_intersection(const SolveArgs& args, const Scenario* file = nullptr);
int solve_merge(const SolveArgs& args);

}  // namespace vigil::tools
