#pragma once
// The solution file vigil.solution/1 (../shared/design/solution-format.md):
// written from a solved Workspace, read back as a warm start. Host only.
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

#include "planner/core/status.hpp"
#include "planner/solver/game_spec.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/options.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::tools {

template <int I, typename Spec>
double wheelbase_of(const Spec& spec) {
  if constexpr (Spec::P::has_steering[I])
    return double(std::get<I>(spec.models).wheelbase_m);
  else
    return 0.0;
}

template <typename Spec, std::size_t... I>
nlohmann::json players_json(const Spec& spec, std::index_sequence<I...>) {
  using P = typename Spec::P;
  nlohmann::json players = nlohmann::json::array();
  auto one = [&](auto ic) {
    constexpr int i = int(decltype(ic)::value);
    nlohmann::json p;
    p["name"] = spec.names[i] ? spec.names[i] : "";
    p["model"] = P::model_name[i];
    if (P::has_steering[i]) p["wheelbase"] = wheelbase_of<i>(spec);
    p["state_offset"] = P::state_offset[i];
    p["state_dim"] = P::state_dim[i];
    p["control_offset"] = P::control_offset[i];
    p["control_dim"] = P::control_dim[i];
    const auto& w = spec.window[i];
    if (i == 0 || w.end <= w.begin)
      p["adversarial_window"] =
          i == 0 ? nlohmann::json(nullptr) : nlohmann::json::array({0.0, 0.0});
    else
      p["adversarial_window"] = {double(w.begin) * double(spec.dt_s),
                                 double(w.end) * double(spec.dt_s)};
    players.push_back(p);
  };
  (one(std::integral_constant<std::size_t, I>{}), ...);
  return players;
}

template <typename Spec, typename WS, typename Stats>
nlohmann::json solution_json(const char* scenario, double t_adv_s, const Spec& spec, const WS& ws,
                             const Stats& st, double solve_time_ms) {
  using P = typename Spec::P;
  constexpr int K = P::K, n = P::n, m = P::m;
  nlohmann::json j;
  j["format"] = "vigil.solution/1";
  j["scenario"] = scenario;
  j["dt"] = double(spec.dt_s);
  j["steps"] = K;
  j["integrator"] = planner::to_string(spec.discretisation.integrator);
  if (spec.discretisation.integrator == planner::Integrator::rk4)
    j["substeps"] = spec.discretisation.substeps;
  j["t_adv"] = t_adv_s;
  j["players"] = players_json(spec, std::make_index_sequence<P::N>{});
  const bool finite = st.status != planner::SolveStatus::invalid_input && ws.has_solution &&
                      planner::strategy_is_finite(ws.solution, ws.gain) &&
                      std::isfinite(double(st.max_violation));
  const planner::SolveStatus status = finite ? st.status : planner::SolveStatus::diverged;
  j["status"] = planner::to_string(status);
  if (st.status == planner::SolveStatus::invalid_input)
    j["input_error"] = planner::to_string(st.input_error);
  j["iterations"] = st.iterations;
  j["outer_iterations"] = st.outer_iterations;
  j["solve_time_ms"] = solve_time_ms;
  nlohmann::json lanes = nlohmann::json::array();
  for (int i = 0; i < P::N; ++i) {
    nlohmann::json pts = nlohmann::json::array();
    for (int p = 0; p < spec.lanes[i].count; ++p)
      pts.push_back({double(spec.lanes[i].points[p].x()), double(spec.lanes[i].points[p].y())});
    lanes.push_back({{"points", pts}, {"half_width", double(spec.lanes[i].half_width_m)}});
  }
  j["lanes"] = lanes;
  if (!finite) return j;  // no NaN or Inf ever appears in the file

  j["max_constraint_violation"] = double(st.max_violation);
  // How settled the plan is (README, "The sweeps"); no NaN or Inf in the file.
  if (std::isfinite(double(st.merit))) j["merit"] = double(st.merit);
  j["last_change"] = double(st.last_change);
  j["last_step_scale"] = double(st.last_step_scale);
  j["stop_reason"] = planner::to_string(st.stop);
  nlohmann::json costs = nlohmann::json::array();
  for (int i = 0; i < P::N; ++i) costs.push_back(double(st.cost[i]));
  j["costs"] = costs;
  nlohmann::json x = nlohmann::json::array(), u = nlohmann::json::array(),
                 gains = nlohmann::json::array();
  for (int k = 0; k <= K; ++k) {
    nlohmann::json r = nlohmann::json::array();
    for (int a = 0; a < n; ++a) r.push_back(double(ws.solution.x[k](a)));
    x.push_back(r);
  }
  for (int k = 0; k < K; ++k) {
    nlohmann::json r = nlohmann::json::array(), g = nlohmann::json::array();
    for (int a = 0; a < m; ++a) r.push_back(double(ws.solution.u[k](a)));
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < n; ++b) g.push_back(double(ws.gain[k](a, b)));
    u.push_back(r);
    gains.push_back(g);
  }
  j["x"] = x;
  j["u"] = u;
  j["P"] = gains;
  return j;
}

// Loads x, u and P of a solution file into ws as the strategy to warm-start
// from. Returns an empty string or what is wrong with the file.
template <typename Spec, typename WS>
std::string load_warm_start(const nlohmann::json& j, const char* scenario, const Spec& spec,
                            WS& ws) {
  using P = typename Spec::P;
  constexpr int K = P::K, n = P::n, m = P::m;
  if (!j.is_object() || j.value("format", "") != "vigil.solution/1")
    return "not a vigil.solution/1 file (key \"format\")";
  if (j.value("scenario", "") != scenario)
    return "scenario is \"" + j.value("scenario", "") + "\", expected \"" + scenario + "\"";
  if (!j.contains("steps") || !j["steps"].is_number_integer() || j["steps"].get<int>() != K)
    return "key \"steps\" must be " + std::to_string(K);
  for (const char* key : {"x", "u", "P"})
    if (!j.contains(key) || !j[key].is_array())
      return std::string("key \"") + key + "\" missing (a diverged solve has no arrays)";
  const auto& x = j["x"];
  const auto& u = j["u"];
  const auto& g = j["P"];
  if (x.size() != std::size_t(K + 1) || u.size() != std::size_t(K) || g.size() != std::size_t(K))
    return "arrays x, u, P must have K+1, K, K rows";
  auto read_row = [](const nlohmann::json& row, int cols, auto&& set) -> bool {
    if (!row.is_array() || row.size() != std::size_t(cols)) return false;
    for (int c = 0; c < cols; ++c) {
      if (!row[c].is_number()) return false;
      const double v = row[c].get<double>();
      if (!std::isfinite(v)) return false;
      set(c, v);
    }
    return true;
  };
  using Scalar = typename P::Scalar;
  for (int k = 0; k <= K; ++k)
    if (!read_row(x[k], n, [&](int c, double v) { ws.solution.x[k](c) = Scalar(v); }))
      return "x[" + std::to_string(k) + "] must hold " + std::to_string(n) + " finite numbers";
  for (int k = 0; k < K; ++k) {
    if (!read_row(u[k], m, [&](int c, double v) { ws.solution.u[k](c) = Scalar(v); }))
      return "u[" + std::to_string(k) + "] must hold " + std::to_string(m) + " finite numbers";
    if (!read_row(g[k], m * n, [&](int c, double v) { ws.gain[k](c / n, c % n) = Scalar(v); }))
      return "P[" + std::to_string(k) + "] must hold " + std::to_string(m * n) + " finite numbers";
  }
  // Multipliers are not in the file: start them afresh.
  for (auto& row : ws.lambda) row.fill(Scalar(0));
  planner::IlqSolver<Spec>::reset_penalties(spec, ws, planner::SolverOptions<Scalar>{});
  ws.has_solution = true;
  return {};
}

}  // namespace vigil::tools
