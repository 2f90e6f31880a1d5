#pragma once
// Scenario files (vigil.scenario/1, JSON; README "Scenario files"): a game
// of a compiled shape (oncoming, intersection) filled from a file, and a
// built-in game written out as one. Host tools only: the planner itself
// never reads files.
//
// The file is read into `Scenario`, checked against the shape's models and
// the game's compiled capacities (every message names the JSON path), then
// copied into the same GameSpec type the built-in headers fill and checked
// by the planner's own validate().
#include <array>
#include <string>
#include <vector>

#include "planner/core/status.hpp"
#include "planner/solver/game_spec.hpp"
#include "planner/solver/validate.hpp"

namespace vigil::tools {

struct PlayerScenario {
  std::string name;          // [A-Za-z0-9_]+: it also names the player's MuJoCo bodies in SIL
  std::string model;         // "bicycle6" | "unicycle4", fixed by the game
  double wheelbase_m = 0.0;  // bicycle6 only
  std::vector<double> x0;    // the model's state, its units
  std::vector<double> input_weights;  // diagonal of R_ii, the model's control order
  std::vector<std::array<double, 2>> lane_points_m;
  double lane_half_width_m = 0.0;
  std::vector<planner::CostTerm<double>> terms;      // player = this player's index
  std::vector<planner::ConstraintRow<double>> rows;  // owner = this player's index
};

struct Scenario {
  std::string game;  // "oncoming" | "intersection"
  double dt_s = 0.1;
  planner::Discretisation discretisation{};
  double t_adv_s = 0.0;  // every player but the ego is adversarial for k dt < t_adv_s
  planner::WindowAnchor anchor = planner::WindowAnchor::relative;
  double state_regularisation = 0.0;
  double control_regularisation = 0.0;
  std::vector<PlayerScenario> players;
};

// Each returns an empty string on success or one message naming the JSON
// path and what is wrong with it.
std::string read_scenario_file(const std::string& path, Scenario& out);
std::string parse_scenario(const std::string& text, Scenario& out);

// The file's text, one key per line and short arrays inline, so that a
// dump diffs and edits well.
std::string scenario_json(const Scenario& s);

// A built-in game ("oncoming", "intersection") as a scenario; false for an
// unknown name.
bool builtin_scenario(const std::string& game, double t_adv_s, Scenario& out);

// The game names read_scenario_file accepts, for messages: "oncoming, intersection".
const char* scenario_games();

// Everything of a GameSpec that a file holds (windows come back as t_adv_s).
template <typename Spec>
Scenario scenario_of(const Spec& spec, const char* game, double t_adv_s) {
  using P = typename Spec::P;
  Scenario s;
  s.game = game;
  s.dt_s = double(spec.dt_s);
  s.discretisation = spec.discretisation;
  s.t_adv_s = t_adv_s;
  s.anchor = spec.anchor;
  s.state_regularisation = double(spec.state_regularisation);
  s.control_regularisation = double(spec.control_regularisation);
  s.players.resize(P::N);
  planner::static_for<P::N>([&](auto I) {
    constexpr int i = I;
    PlayerScenario& p = s.players[i];
    p.name = spec.names[i] ? spec.names[i] : "";
    p.model = P::model_name[i];
    if constexpr (P::has_steering[i]) p.wheelbase_m = double(std::get<i>(spec.models).wheelbase_m);
    for (int a = 0; a < P::state_dim[i]; ++a)
      p.x0.push_back(double(spec.x0(P::state_offset[i] + a)));
    for (int a = 0; a < P::control_dim[i]; ++a)
      p.input_weights.push_back(double(spec.input_weight(P::control_offset[i] + a)));
    const auto& lane = spec.lanes[i];
    for (int k = 0; k < lane.count; ++k)
      p.lane_points_m.push_back({double(lane.points[k](0)), double(lane.points[k](1))});
    p.lane_half_width_m = double(lane.half_width_m);
  });
  for (int t = 0; t < spec.num_terms; ++t) {
    const auto& in = spec.terms[t];
    planner::CostTerm<double> term{in.kind,        in.phase,          in.player,     in.other,
                                   in.state_index, double(in.weight), double(in.ref)};
    s.players[in.player].terms.push_back(term);
  }
  for (int r = 0; r < spec.num_rows; ++r) {
    const auto& in = spec.rows[r];
    s.players[in.owner].rows.push_back({in.kind, in.owner, in.other, double(in.bound)});
  }
  return s;
}

// A file lane's points into a compiled polyline of any scalar; the caller
// keeps their number within the polyline's kMaxPoints.
template <typename Lane>
void fill_lane_points(const std::vector<std::array<double, 2>>& points_m, Lane& lane) {
  using Scalar = typename Lane::Point::Scalar;
  lane.count = int(points_m.size());
  for (int k = 0; k < lane.count; ++k)
    lane.points[std::size_t(k)] << Scalar(points_m[std::size_t(k)][0]),
        Scalar(points_m[std::size_t(k)][1]);
}

// Why the planner's validate() rejected a game, in the file's terms.
std::string explain_rejection(planner::InputError e, const Scenario& s, double t_adv_s, int steps);

// Fills `spec` from a checked scenario at t_adv_s (the file's own value
// unless the command line overrides it). spec.names point into s: keep s
// alive while spec is used. Returns an empty string or the reason.
template <typename Spec>
std::string to_game_spec(const Scenario& s, double t_adv_s, Spec& spec) {
  using P = typename Spec::P;
  using Scalar = typename Spec::Scalar;
  if (int(s.players.size()) != P::N)
    return "the file's game \"" + s.game + "\" has " + std::to_string(s.players.size()) +
           " players; this tool's compiled game has " + std::to_string(P::N);
  for (int i = 0; i < P::N; ++i)
    if (s.players[i].model != P::model_name[i])
      return "players[" + std::to_string(i) + "] is a " + s.players[i].model +
             "; this tool's compiled game has a " + P::model_name[i] + " there";
  spec = Spec{};
  spec.dt_s = Scalar(s.dt_s);
  spec.discretisation = s.discretisation;
  spec.anchor = s.anchor;
  spec.state_regularisation = Scalar(s.state_regularisation);
  spec.control_regularisation = Scalar(s.control_regularisation);
  std::string error;
  planner::static_for<P::N>([&](auto I) {
    constexpr int i = I;
    const PlayerScenario& p = s.players[i];
    spec.names[i] = p.name.c_str();
    if constexpr (P::has_steering[i]) std::get<i>(spec.models).wheelbase_m = Scalar(p.wheelbase_m);
    for (int a = 0; a < P::state_dim[i]; ++a) spec.x0(P::state_offset[i] + a) = Scalar(p.x0[a]);
    for (int a = 0; a < P::control_dim[i]; ++a)
      spec.input_weight(P::control_offset[i] + a) = Scalar(p.input_weights[a]);
    auto& lane = spec.lanes[i];
    if (int(p.lane_points_m.size()) > Spec::Lane::kMaxPoints) {
      error =
          "players[" + std::to_string(i) + "].lane.points_m: too many points for the compiled lane";
      return;
    }
    fill_lane_points(p.lane_points_m, lane);
    lane.half_width_m = Scalar(p.lane_half_width_m);
    for (const auto& t : p.terms) {
      const planner::CostTerm<Scalar> term{t.kind,        t.phase,          std::int8_t(i), t.other,
                                           t.state_index, Scalar(t.weight), Scalar(t.ref)};
      if (!spec.add_term(term) && error.empty())
        error = "more cost terms than the compiled game holds (" + std::to_string(Spec::kMaxTerms) +
                ")";
    }
    for (const auto& r : p.rows) {
      const planner::ConstraintRow<Scalar> row{r.kind, std::int8_t(i), r.other, Scalar(r.bound)};
      if (!spec.add_row(row) && error.empty())
        error = "more constraint rows than the compiled game holds (" +
                std::to_string(Spec::kMaxRows) + ")";
    }
  });
  if (!error.empty()) return error;
  const int steps = planner::steps_before(Scalar(t_adv_s), spec.dt_s);
  for (int i = 1; i < P::N; ++i) spec.window[i] = planner::Window{0, steps};
  const planner::InputError e = planner::validate(spec);
  if (e != planner::InputError::none) return explain_rejection(e, s, t_adv_s, P::K);
  return {};
}

}  // namespace vigil::tools
