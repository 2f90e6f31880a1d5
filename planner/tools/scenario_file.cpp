#include "scenario_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"

namespace vigil::tools {
namespace {

// Ordered: a dump keeps the order a person reads the game in, and errors
// name the first bad key in file order.
using json = nlohmann::ordered_json;

constexpr const char* kFormat = "vigil.scenario/1";

struct ModelInfo {
  const char* name;
  int states, controls;
  bool steering;
  const char* state_layout;    // for messages: what x0 holds, in order, with units
  const char* control_layout;  // what input_weights weigh
};

const ModelInfo kBicycle6{planner::Bicycle6<double>::kName,
                          planner::Bicycle6<double>::kStates,
                          planner::Bicycle6<double>::kControls,
                          planner::Bicycle6<double>::kHasSteering,
                          "p_x m, p_y m, theta rad, v m/s, phi rad, a m/s^2",
                          "omega rad/s, j m/s^3"};
const ModelInfo kUnicycle4{
    planner::Unicycle4<double>::kName,     planner::Unicycle4<double>::kStates,
    planner::Unicycle4<double>::kControls, planner::Unicycle4<double>::kHasSteering,
    "p_x m, p_y m, theta rad, v m/s",      "omega rad/s, a m/s^2"};

// A compiled game: its players' models and what its GameSpec can hold.
struct Shape {
  const char* game;
  std::vector<const ModelInfo*> models;
  int max_terms, max_rows, max_points;
};

template <typename Spec>
Shape shape(const char* game, std::vector<const ModelInfo*> models) {
  return {game, std::move(models), Spec::kMaxTerms, Spec::kMaxRows, Spec::Lane::kMaxPoints};
}

const std::vector<Shape>& shapes() {
  static const std::vector<Shape> all = {
      shape<planner::scenario::OncomingSpec<double>>("oncoming", {&kBicycle6, &kBicycle6}),
      shape<planner::scenario::IntersectionSpec<double>>("intersection",
                                                         {&kBicycle6, &kBicycle6, &kUnicycle4}),
  };
  return all;
}

// Enumerations as the file spells them, in the order of their enum.
const std::vector<const char*> kTermKinds = {"lane_centre", "speed", "state_ref", "proximity",
                                             "adversarial"};
const std::vector<const char*> kPhases = {"always", "adversarial", "cooperative"};
const std::vector<const char*> kRowKinds = {"proximity", "lane",      "speed_min",
                                            "speed_max", "steer_min", "steer_max"};
const std::vector<const char*> kAnchors = {"relative", "absolute"};
const std::vector<const char*> kIntegrators = {"rk4", "euler"};

std::string join(const std::vector<const char*>& names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// Thrown inside the reader only; parse_scenario turns it into its result.
struct Bad {
  std::string message;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Bad{(path.empty() ? std::string("(top level)") : path) + ": " + what};
}

// For messages: 12 digits show what a person typed without round-off noise.
std::string number_text(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string described(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number()) return "number " + v.dump();
  if (v.is_string()) return "string " + v.dump();
  if (v.is_array()) return "an array";
  return "an object";
}

std::string child(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}
std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// An object whose keys must all be in `allowed`.
class Fields {
 public:
  Fields(const json& v, std::string path, std::initializer_list<const char*> allowed)
      : v_(v), path_(std::move(path)) {
    if (!v.is_object()) fail(path_, "expected an object, got " + described(v));
    for (auto it = v.begin(); it != v.end(); ++it) {
      bool known = false;
      for (const char* a : allowed) known = known || it.key() == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(path_, "unknown field \"" + it.key() + "\" (allowed: " + list + ")");
      }
    }
  }
  bool has(const char* key) const { return v_.contains(key); }
  const json& required(const char* key) const {
    if (!has(key)) fail(path_, "missing required field \"" + std::string(key) + "\"");
    return v_.at(key);
  }
  std::string at(const char* key) const { return child(path_, key); }
  const std::string& path() const { return path_; }

 private:
  const json& v_;
  std::string path_;
};

double number(const json& v, const std::string& path) {
  if (!v.is_number()) fail(path, "expected a number, got " + described(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(path, "must be a finite number");
  return d;
}

double at_least(const json& v, const std::string& path, double lo, bool strict) {
  const double d = number(v, path);
  if (strict ? !(d > lo) : !(d >= lo))
    fail(path, std::string("must be ") + (strict ? "> " : ">= ") + number_text(lo) + ", got " +
                   number_text(d));
  return d;
}

int integer(const json& v, const std::string& path) {
  if (!v.is_number_integer()) fail(path, "expected a whole number, got " + described(v));
  if (v.is_number_unsigned()
          ? v.get<std::uint64_t>() > 1000000u
          : (v.get<std::int64_t>() < -1000000 || v.get<std::int64_t>() > 1000000))
    fail(path, "whole number " + v.dump() + " is out of range");
  return int(v.get<std::int64_t>());
}

std::string text(const json& v, const std::string& path) {
  if (!v.is_string()) fail(path, "expected a string, got " + described(v));
  return v.get<std::string>();
}

// The position of a value in `names`, as the enum it spells.
template <typename Enum>
Enum choice(const json& v, const std::string& path, const std::vector<const char*>& names) {
  const std::string s = text(v, path);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (s == names[i]) return Enum(i);
  fail(path, "unknown value \"" + s + "\" (allowed: " + join(names) + ")");
}

// x0 or input_weights of one model: `what` is "state" or "control".
std::vector<double> numbers(const json& v, const std::string& path, std::size_t want,
                            const char* layout, const char* model, const char* what,
                            bool non_negative) {
  if (!v.is_array()) fail(path, "expected an array of numbers, got " + described(v));
  if (v.size() != want)
    fail(path, std::string("a ") + model + " " + what + " has " + std::to_string(want) +
                   " entries (" + layout + "), got " + std::to_string(v.size()));
  std::vector<double> out;
  for (std::size_t a = 0; a < v.size(); ++a)
    out.push_back(non_negative ? at_least(v[a], item(path, a), 0.0, false)
                               : number(v[a], item(path, a)));
  return out;
}

// The checks an index into the game's players needs, in the file's words.
int other_player(const json& v, const std::string& path, const Shape& sh, int owner) {
  const int o = integer(v, path);
  const int n = int(sh.models.size());
  if (o < 0 || o >= n)
    fail(path, "player " + std::to_string(o) + " out of range (the " + sh.game +
                   " game has players 0.." + std::to_string(n - 1) + ")");
  if (o == owner)
    fail(path, "must be another player than its owner (" + std::to_string(owner) + ")");
  return o;
}

void forbid(const Fields& f, const char* key, const std::string& why) {
  if (f.has(key)) fail(f.at(key), why);
}

planner::CostTerm<double> read_term(const json& v, const std::string& path, const Shape& sh,
                                    int owner) {
  using planner::TermKind;
  const Fields f(v, path, {"kind", "phase", "other", "state_index", "weight", "ref"});
  planner::CostTerm<double> t;
  t.kind = choice<TermKind>(f.required("kind"), f.at("kind"), kTermKinds);
  const std::string kind = kTermKinds[std::size_t(t.kind)];
  t.player = std::int8_t(owner);
  if (f.has("phase")) t.phase = choice<planner::Phase>(v.at("phase"), f.at("phase"), kPhases);
  const bool pair = t.kind == TermKind::proximity || t.kind == TermKind::adversarial;
  if (pair)
    t.other = std::int8_t(other_player(f.required("other"), f.at("other"), sh, owner));
  else
    forbid(f, "other", "only proximity and adversarial terms have another player");
  const ModelInfo& m = *sh.models[std::size_t(owner)];
  if (t.kind == TermKind::state_ref) {
    const int s = integer(f.required("state_index"), f.at("state_index"));
    if (s < 0 || s >= m.states)
      fail(f.at("state_index"), std::to_string(s) + " out of range (a " + m.name +
                                    " state has indices 0.." + std::to_string(m.states - 1) + ": " +
                                    m.state_layout + ")");
    t.state_index = std::int8_t(s);
  } else {
    forbid(f, "state_index", "only state_ref terms have a state_index");
  }
  t.weight = at_least(f.required("weight"), f.at("weight"), 0.0, false);
  if (t.kind == TermKind::lane_centre || t.kind == TermKind::adversarial)
    forbid(f, "ref", kind + " terms have no ref");
  else if (t.kind == TermKind::proximity)
    // d_prox m: the term acts only closer than it, so ref <= 0 would never act.
    t.ref = at_least(f.required("ref"), f.at("ref"), 0.0, true);
  else
    t.ref = number(f.required("ref"), f.at("ref"));
  return t;
}

planner::ConstraintRow<double> read_row(const json& v, const std::string& path, const Shape& sh,
                                        int owner) {
  using planner::RowKind;
  const Fields f(v, path, {"kind", "other", "bound"});
  planner::ConstraintRow<double> r;
  r.kind = choice<RowKind>(f.required("kind"), f.at("kind"), kRowKinds);
  r.owner = std::int8_t(owner);
  const std::string kind = kRowKinds[std::size_t(r.kind)];
  const ModelInfo& m = *sh.models[std::size_t(owner)];
  if ((r.kind == RowKind::steer_min || r.kind == RowKind::steer_max) && !m.steering)
    fail(f.at("kind"), kind + " needs a steering angle; a " + m.name + " has none");
  if (r.kind == RowKind::proximity)
    r.other = std::int8_t(other_player(f.required("other"), f.at("other"), sh, owner));
  else
    forbid(f, "other", "only proximity rows have another player");
  // Distances and the steering magnitude cannot be negative; speed bounds can.
  const bool magnitude = r.kind != RowKind::speed_min && r.kind != RowKind::speed_max;
  r.bound = magnitude ? at_least(f.required("bound"), f.at("bound"), 0.0, false)
                      : number(f.required("bound"), f.at("bound"));
  // The bicycle's yaw rate is v tan(phi) / L: a bound at or past pi/2 would
  // let the solver turn the wheels through the singularity that the steering
  // limit of scenarios.md exists to keep it from.
  constexpr double kHalfPi = 1.5707963267948966;
  if ((r.kind == RowKind::steer_min || r.kind == RowKind::steer_max) && !(r.bound < kHalfPi))
    fail(f.at("bound"), "a steering bound must be < pi/2 rad (" + number_text(kHalfPi) +
                            ", where tan(phi) is singular), got " + number_text(r.bound));
  return r;
}

bool good_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// An optional array field of one player whose items count against a
// capacity shared by every player (`so_far` carries the count across them).
template <typename ReadItem>
void read_list(const Fields& f, const json& v, const char* key, const char* one, int capacity,
               int& so_far, const Shape& sh, ReadItem&& read_item) {
  if (!f.has(key)) return;
  const json& items = v.at(key);
  if (!items.is_array()) fail(f.at(key), "expected an array, got " + described(items));
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (++so_far > capacity)
      fail(item(f.at(key), k), std::string("one ") + one + " too many: the compiled " +
                                   std::string(sh.game) + " game holds " +
                                   std::to_string(capacity) + " over all players");
    read_item(items[k], item(f.at(key), k));
  }
}

// The planner's lane terms measure only the distance to the centre line, so
// a lane listed against the direction of travel solves like the right one;
// but SIL's progress, its agents' lane keeping and the bends all follow the
// points' order, and would run backwards. The direction is taken where the
// planner's nearest_point puts the player (the earlier segment at a vertex).
void check_lane_direction(const PlayerScenario& p, const std::string& pts_path,
                          const std::string& x0_path) {
  planner::Polyline<double> lane;
  fill_lane_points(p.lane_points_m, lane);
  const auto near = planner::nearest_point(lane, Eigen::Vector2d(p.x0[0], p.x0[1]));
  // The normal is the segment's direction turned left: turn it back.
  const double along_x = near.normal(1), along_y = -near.normal(0);
  const double theta = p.x0[2];  // from +y: the heading is (sin theta, cos theta)
  const double cos_angle = along_x * std::sin(theta) + along_y * std::cos(theta);
  // A little slack so that a heading at exactly 90 degrees is not a draw of rounding.
  if (cos_angle < -1e-9) {
    const double deg = std::acos(std::max(-1.0, cos_angle)) * 180.0 / 3.141592653589793;
    fail(pts_path, "the lane runs against the player's initial heading: at the point nearest " +
                       x0_path + " (" + number_text(p.x0[0]) + ", " + number_text(p.x0[1]) +
                       ") it points " + number_text(std::round(deg)) + " degrees away from " +
                       x0_path + "[2] = " + number_text(theta) +
                       " rad (from +y); list the points in the direction of travel");
  }
}

PlayerScenario read_player(const json& v, const std::string& path, const Shape& sh, int i,
                           double control_regularisation, int& terms_so_far, int& rows_so_far) {
  const Fields f(
      v, path,
      {"name", "model", "wheelbase_m", "x0", "input_weights", "lane", "terms", "constraints"});
  const ModelInfo& m = *sh.models[std::size_t(i)];
  PlayerScenario p;
  p.model = m.name;
  p.name = text(f.required("name"), f.at("name"));
  if (!good_name(p.name))
    fail(f.at("name"), "\"" + p.name + "\" must be letters, digits and _ (it names MuJoCo bodies)");
  if (f.has("model") && text(v.at("model"), f.at("model")) != m.name)
    fail(f.at("model"), "the " + std::string(sh.game) + " game has a " + m.name + " as player " +
                            std::to_string(i) + ", not \"" + v.at("model").get<std::string>() +
                            "\"");
  if (m.steering)
    p.wheelbase_m = at_least(f.required("wheelbase_m"), f.at("wheelbase_m"), 0.0, true);
  else
    forbid(f, "wheelbase_m",
           std::string("only bicycle6 players have a wheelbase; this one is a ") + m.name);
  p.x0 = numbers(f.required("x0"), f.at("x0"), std::size_t(m.states), m.state_layout, m.name,
                 "state", false);
  p.input_weights = numbers(f.required("input_weights"), f.at("input_weights"),
                            std::size_t(m.controls), m.control_layout, m.name, "control", true);
  // validate()'s rule: a player's best response needs R_ii + regularisation
  // positive definite, so a zero weight needs control_regularisation > 0.
  for (std::size_t a = 0; a < p.input_weights.size(); ++a)
    if (!(p.input_weights[a] + control_regularisation > 0.0))
      fail(item(f.at("input_weights"), a),
           "must be > 0 while control_regularisation is 0 (R_ii + control_regularisation must be "
           "positive for the player's best response to exist), got " +
               number_text(p.input_weights[a]));

  const std::string lane_path = f.at("lane");
  const Fields lane(f.required("lane"), lane_path, {"points_m", "half_width_m"});
  const json& pts = lane.required("points_m");
  const std::string pts_path = lane.at("points_m");
  if (!pts.is_array()) fail(pts_path, "expected an array of [x, y] points, got " + described(pts));
  if (pts.size() < 2 || pts.size() > std::size_t(sh.max_points))
    fail(pts_path, "a lane needs 2.." + std::to_string(sh.max_points) +
                       " points (the compiled Polyline holds " + std::to_string(sh.max_points) +
                       "), got " + std::to_string(pts.size()));
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const std::string pk = item(pts_path, k);
    if (!pts[k].is_array() || pts[k].size() != 2)
      fail(pk, "expected a point [x m, y m], got " + described(pts[k]));
    const std::array<double, 2> q{number(pts[k][0], item(pk, 0)), number(pts[k][1], item(pk, 1))};
    if (k > 0) {
      const auto& prev = p.lane_points_m.back();
      if (std::hypot(q[0] - prev[0], q[1] - prev[1]) < 1e-6)
        fail(pk, "zero-length segment: the same point as " + item(pts_path, k - 1));
    }
    p.lane_points_m.push_back(q);
  }
  p.lane_half_width_m = at_least(lane.required("half_width_m"), lane.at("half_width_m"), 0.0, true);
  check_lane_direction(p, pts_path, f.at("x0"));

  read_list(
      f, v, "terms", "cost term", sh.max_terms, terms_so_far, sh,
      [&](const json& t, const std::string& at) { p.terms.push_back(read_term(t, at, sh, i)); });
  read_list(
      f, v, "constraints", "constraint", sh.max_rows, rows_so_far, sh,
      [&](const json& r, const std::string& at) { p.rows.push_back(read_row(r, at, sh, i)); });
  // One lane width, not two: the planner's lane row enforces its own bound,
  // while SIL's lane departures, the solution file and the plots use the
  // lane's half_width_m. Were they allowed to differ, a run would be judged
  // against a lane other than the one it was planned in.
  for (std::size_t k = 0; k < p.rows.size(); ++k)
    if (p.rows[k].kind == planner::RowKind::lane && p.rows[k].bound != p.lane_half_width_m)
      fail(item(f.at("constraints"), k) + ".bound",
           "a lane row's bound (d_lane " + number_text(p.rows[k].bound) + " m) must equal " +
               lane.at("half_width_m") + " (" + number_text(p.lane_half_width_m) +
               " m): the planner enforces the row's bound, SIL's lane departures, the solution "
               "file and the plots use the lane's half width");
  return p;
}

Scenario read(const json& root) {
  const Fields f(root, "",
                 {"format", "game", "dt_s", "integrator", "substeps", "t_adv_s", "window_anchor",
                  "state_regularisation", "control_regularisation", "players"});
  const std::string format = text(f.required("format"), "format");
  if (format != kFormat)
    fail("format", "expected \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  Scenario s;
  s.game = text(f.required("game"), "game");
  const Shape* sh = nullptr;
  for (const Shape& c : shapes())
    if (s.game == c.game) sh = &c;
  if (!sh)
    fail("game", "unknown game \"" + s.game + "\" (compiled games: " + scenario_games() + ")");
  s.dt_s = at_least(f.required("dt_s"), "dt_s", 0.0, true);
  if (f.has("integrator"))
    s.discretisation.integrator =
        choice<planner::Integrator>(root.at("integrator"), "integrator", kIntegrators);
  if (f.has("substeps")) {
    s.discretisation.substeps = integer(root.at("substeps"), "substeps");
    if (s.discretisation.substeps < 1 || s.discretisation.substeps > 16)
      fail("substeps", "must be 1..16, got " + std::to_string(s.discretisation.substeps));
  }
  s.t_adv_s = at_least(f.required("t_adv_s"), "t_adv_s", 0.0, false);
  if (f.has("window_anchor"))
    s.anchor = choice<planner::WindowAnchor>(root.at("window_anchor"), "window_anchor", kAnchors);
  if (f.has("state_regularisation"))
    s.state_regularisation =
        at_least(root.at("state_regularisation"), "state_regularisation", 0, false);
  if (f.has("control_regularisation"))
    s.control_regularisation =
        at_least(root.at("control_regularisation"), "control_regularisation", 0, false);

  const json& players = f.required("players");
  if (!players.is_array()) fail("players", "expected an array, got " + described(players));
  if (players.size() != sh->models.size()) {
    std::vector<const char*> models;
    for (const ModelInfo* m : sh->models) models.push_back(m->name);
    fail("players", "the " + s.game + " game has " + std::to_string(sh->models.size()) +
                        " players (" + join(models) + "), the file lists " +
                        std::to_string(players.size()));
  }
  int terms = 0, rows = 0;
  std::set<std::string> names;
  for (std::size_t i = 0; i < players.size(); ++i) {
    s.players.push_back(read_player(players[i], item("players", i), *sh, int(i),
                                    s.control_regularisation, terms, rows));
    if (!names.insert(s.players.back().name).second)
      fail(item("players", i) + ".name", "\"" + s.players.back().name + "\" is used twice");
  }
  return s;
}

// JSON allows a key twice in one object and nlohmann keeps the last, so an
// edit that adds a key already further up would silently lose to it (or
// win, depending on where it went). The parser's callback sees every key as
// it is read; this keeps, per open object or array, the keys seen so far and
// where it is, so that the message names the object's path.
class DuplicateKeys {
 public:
  bool see(json::parse_event_t event, const json& parsed) {
    using E = json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        open_.push_back({event == E::array_start, 0, {}, {}});
        break;
      case E::key: {
        Open& o = open_.back();
        o.key = parsed.get<std::string>();
        if (!o.keys.insert(o.key).second)
          fail(path_of_top(), "field \"" + o.key + "\" appears twice (JSON would keep the last)");
        break;
      }
      case E::object_end:
      case E::array_end:
        open_.pop_back();
        element_done();
        break;
      case E::value:
        element_done();
        break;
    }
    return true;
  }

 private:
  struct Open {
    bool array;
    std::size_t done;  // array: elements read so far, the index of the one being read
    std::string key;   // object: the key being read
    std::set<std::string> keys;
  };
  void element_done() {
    if (!open_.empty() && open_.back().array) ++open_.back().done;
  }
  // The path of the innermost open object, as the reader spells paths.
  std::string path_of_top() const {
    std::string path;
    for (std::size_t i = 0; i + 1 < open_.size(); ++i)
      path = open_[i].array ? item(path, open_[i].done) : child(path, open_[i].key.c_str());
    return path;
  }
  std::vector<Open> open_;
};

// Short arrays and flat objects on one line, everything else one key per line.
bool flat(const json& v) {
  if (v.is_primitive()) return true;
  for (const auto& e : v) {
    if (e.is_primitive()) continue;
    if (v.is_object() || e.is_object()) return false;
    for (const auto& ee : e)
      if (!ee.is_primitive()) return false;
  }
  return true;
}

void write_flat(std::string& out, const json& v) {
  if (v.is_primitive()) {
    out += v.dump();
    return;
  }
  const bool obj = v.is_object();
  out += obj ? "{" : "[";
  bool first = true;
  for (auto it = v.begin(); it != v.end(); ++it) {
    out += first ? "" : ", ";
    first = false;
    if (obj) out += json(it.key()).dump() + ": ";
    write_flat(out, *it);
  }
  out += obj ? "}" : "]";
}

void write(std::string& out, const json& v, int indent) {
  if (flat(v)) {
    write_flat(out, v);
    return;
  }
  const bool obj = v.is_object();
  const std::string pad(std::size_t(indent + 2), ' ');
  out += obj ? "{\n" : "[\n";
  bool first = true;
  for (auto it = v.begin(); it != v.end(); ++it) {
    out += first ? pad : ",\n" + pad;
    first = false;
    if (obj) out += json(it.key()).dump() + ": ";
    write(out, *it, indent + 2);
  }
  out += "\n" + std::string(std::size_t(indent), ' ') + (obj ? "}" : "]");
}

}  // namespace

const char* scenario_games() { return "oncoming, intersection"; }

std::string parse_scenario(const std::string& content, Scenario& out) {
  json root;
  try {
    // The parser copies its callback: the state stays here, held by reference.
    DuplicateKeys keys;
    root = json::parse(content, [&keys](int /*depth*/, json::parse_event_t event, json& parsed) {
      return keys.see(event, parsed);
    });
  } catch (const Bad& b) {
    return b.message;
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const std::size_t tag = what.find("] ");
    if (tag != std::string::npos) what.erase(0, tag + 2);
    return "not valid JSON (byte " + std::to_string(e.byte) + "): " + what;
  } catch (const json::exception& e) {
    // Overflowing numbers (1e400) land here: JSON has no infinities.
    std::string what = e.what();
    const std::size_t tag = what.find("] ");
    if (tag != std::string::npos) what.erase(0, tag + 2);
    return "not valid JSON: " + what + " (numbers must be finite)";
  }
  try {
    out = read(root);
  } catch (const Bad& b) {
    return b.message;
  }
  return {};
}

std::string read_scenario_file(const std::string& path, Scenario& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file (" + std::string(std::strerror(errno)) + ")";
  std::ostringstream content;
  content << in.rdbuf();
  return parse_scenario(content.str(), out);
}

std::string scenario_json(const Scenario& s) {
  json j;
  j["format"] = kFormat;
  j["game"] = s.game;
  j["dt_s"] = s.dt_s;
  j["integrator"] = kIntegrators[std::size_t(s.discretisation.integrator)];
  j["substeps"] = s.discretisation.substeps;
  j["t_adv_s"] = s.t_adv_s;
  j["window_anchor"] = kAnchors[std::size_t(s.anchor)];
  j["state_regularisation"] = s.state_regularisation;
  j["control_regularisation"] = s.control_regularisation;
  json players = json::array();
  for (const PlayerScenario& p : s.players) {
    json pj;
    pj["name"] = p.name;
    pj["model"] = p.model;
    if (p.model == kBicycle6.name) pj["wheelbase_m"] = p.wheelbase_m;
    pj["x0"] = p.x0;
    pj["input_weights"] = p.input_weights;
    json lane;
    lane["points_m"] = p.lane_points_m;
    lane["half_width_m"] = p.lane_half_width_m;
    pj["lane"] = lane;
    json terms = json::array();
    for (const auto& t : p.terms) {
      json tj;
      tj["kind"] = kTermKinds[std::size_t(t.kind)];
      if (t.phase != planner::Phase::always) tj["phase"] = kPhases[std::size_t(t.phase)];
      if (t.kind == planner::TermKind::proximity || t.kind == planner::TermKind::adversarial)
        tj["other"] = int(t.other);
      if (t.kind == planner::TermKind::state_ref) tj["state_index"] = int(t.state_index);
      tj["weight"] = t.weight;
      if (t.kind != planner::TermKind::lane_centre && t.kind != planner::TermKind::adversarial)
        tj["ref"] = t.ref;
      terms.push_back(tj);
    }
    pj["terms"] = terms;
    json rows = json::array();
    for (const auto& r : p.rows) {
      json rj;
      rj["kind"] = kRowKinds[std::size_t(r.kind)];
      if (r.kind == planner::RowKind::proximity) rj["other"] = int(r.other);
      rj["bound"] = r.bound;
      rows.push_back(rj);
    }
    pj["constraints"] = rows;
    players.push_back(pj);
  }
  j["players"] = players;
  std::string out;
  write(out, j, 0);
  return out + "\n";
}

bool builtin_scenario(const std::string& game, double t_adv_s, Scenario& out) {
  using namespace planner::scenario;
  if (game == "oncoming")
    out = scenario_of(oncoming<double>(0), "oncoming", t_adv_s);
  else if (game == "intersection")
    out = scenario_of(intersection<double>(0), "intersection", t_adv_s);
  else
    return false;
  return true;
}

std::string explain_rejection(planner::InputError e, const Scenario& s, double t_adv_s, int steps) {
  std::string why;
  switch (e) {
    case planner::InputError::bad_window:
      why = "t_adv_s = " + number_text(t_adv_s) +
            " s: the adversarial window must lie within the "
            "horizon [0, " +
            number_text(steps * s.dt_s) + "] s (" + std::to_string(steps) + " steps of " +
            number_text(s.dt_s) + " s)";
      break;
    case planner::InputError::non_finite_state:
      why = "x0 is not finite";
      break;
    case planner::InputError::bad_lane:
      why = "a lane has fewer than 2 points, a segment shorter than 1e-6 m or a bad half width";
      break;
    case planner::InputError::bad_parameter:
      why = "dt_s, substeps, a wheelbase, a weight, an index or a bound is out of range";
      break;
    default:
      why = "see the planner's InputError";
      break;
  }
  return std::string("the planner rejected the game (") + planner::to_string(e) + "): " + why;
}

}  // namespace vigil::tools
