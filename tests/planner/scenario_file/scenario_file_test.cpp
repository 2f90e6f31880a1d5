// Scenario files (planner/tools/scenario_file.hpp): the checked-in files are
// the dump of the headers, a dump loads back into the built-in GameSpec
// field for field, an edit reaches the spec, and every kind of mistake gets
// a message that names the JSON path.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/tools/scenario_file.hpp"

namespace {

using namespace vigil;
using tools::Scenario;
using json = nlohmann::ordered_json;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string dump_text(const char* game) {
  Scenario s;
  EXPECT_TRUE(tools::builtin_scenario(game, 2.5, s));
  return tools::scenario_json(s);
}

json dump_json(const char* game) { return json::parse(dump_text(game)); }

// The loader's message for a document (empty when it loads).
std::string error_of(const json& doc) {
  Scenario s;
  return tools::parse_scenario(doc.dump(), s);
}

// A cost term or constraint row with its owner, as a comparable tuple.
template <typename Spec>
std::vector<std::vector<double>> terms_of(const Spec& g, int player) {
  std::vector<std::vector<double>> out;
  for (int t = 0; t < g.num_terms; ++t) {
    const auto& c = g.terms[t];
    if (c.player == player)
      out.push_back({double(c.kind), double(c.phase), double(c.player), double(c.other),
                     double(c.state_index), c.weight, c.ref});
  }
  return out;
}
template <typename Spec>
std::vector<std::vector<double>> rows_of(const Spec& g, int owner) {
  std::vector<std::vector<double>> out;
  for (int r = 0; r < g.num_rows; ++r) {
    const auto& c = g.rows[r];
    if (c.owner == owner)
      out.push_back({double(c.kind), double(c.owner), double(c.other), c.bound});
  }
  return out;
}

// Every field of two games, exactly. Terms and rows are compared per owner
// in order: each player's cost and constraints are summed separately, and
// the file lists them under their player.
template <typename Spec>
void expect_same_game(const Spec& a, const Spec& b) {
  using P = typename Spec::P;
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_EQ(a.discretisation.integrator, b.discretisation.integrator);
  EXPECT_EQ(a.discretisation.substeps, b.discretisation.substeps);
  EXPECT_TRUE(a.x0 == b.x0);
  EXPECT_TRUE(a.input_weight == b.input_weight);
  EXPECT_EQ(a.state_regularisation, b.state_regularisation);
  EXPECT_EQ(a.control_regularisation, b.control_regularisation);
  EXPECT_EQ(a.anchor, b.anchor);
  EXPECT_EQ(a.num_terms, b.num_terms);
  EXPECT_EQ(a.num_rows, b.num_rows);
  planner::static_for<P::N>([&](auto I) {
    if constexpr (P::has_steering[I]) {
      EXPECT_EQ(std::get<I>(a.models).wheelbase_m, std::get<I>(b.models).wheelbase_m);
    }
  });
  for (int i = 0; i < P::N; ++i) {
    SCOPED_TRACE("player " + std::to_string(i));
    EXPECT_STREQ(a.names[i], b.names[i]);
    EXPECT_EQ(a.lanes[i].count, b.lanes[i].count);
    EXPECT_EQ(a.lanes[i].half_width_m, b.lanes[i].half_width_m);
    for (int k = 0; k < a.lanes[i].count; ++k)
      EXPECT_TRUE(a.lanes[i].points[k] == b.lanes[i].points[k]);
    EXPECT_EQ(a.window[i].begin, b.window[i].begin);
    EXPECT_EQ(a.window[i].end, b.window[i].end);
    EXPECT_EQ(terms_of(a, i), terms_of(b, i));
    EXPECT_EQ(rows_of(a, i), rows_of(b, i));
  }
}

TEST(ScenarioFile, CheckedInFilesAreTheDumpOfTheHeaders) {
  for (const char* game : {"oncoming", "intersection"}) {
    SCOPED_TRACE(game);
    const std::string path = std::string(VIGIL_SCENARIOS_DIR) + "/" + game + ".json";
    EXPECT_EQ(slurp(path), dump_text(game))
        << path << " drifted from the header: vigil-solve --dump-scenario " << game << " --out "
        << path;
  }
}

TEST(ScenarioFile, OncomingDumpLoadsBackAsTheBuiltInGame) {
  using Spec = planner::scenario::OncomingSpec<double, 150>;
  Scenario s;
  ASSERT_EQ(tools::read_scenario_file(std::string(VIGIL_SCENARIOS_DIR) + "/oncoming.json", s), "");
  Spec loaded;
  ASSERT_EQ(tools::to_game_spec(s, s.t_adv_s, loaded), "");
  expect_same_game(loaded,
                   planner::scenario::oncoming<double, 150>(planner::steps_before(2.5, 0.1)));
  EXPECT_EQ(loaded.window[1].end, 25);
}

TEST(ScenarioFile, IntersectionDumpLoadsBackAsTheBuiltInGameAtAnotherHorizonAndTAdv) {
  using Spec = planner::scenario::IntersectionSpec<double, 100>;
  Scenario s;
  ASSERT_EQ(tools::read_scenario_file(std::string(VIGIL_SCENARIOS_DIR) + "/intersection.json", s),
            "");
  Spec loaded;
  ASSERT_EQ(tools::to_game_spec(s, 0.5, loaded), "");  // a command line's --t-adv 0.5
  expect_same_game(loaded,
                   planner::scenario::intersection<double, 100>(planner::steps_before(0.5, 0.1)));
  EXPECT_EQ(loaded.window[2].end, 5);
}

TEST(ScenarioFile, AnEditReachesTheGame) {
  json doc = dump_json("oncoming");
  doc["players"][1]["lane"]["points_m"] = {{-3.0, 1000.0}, {-3.0, -1000.0}};
  doc["players"][0]["x0"][1] = -20.0;
  doc["players"][1]["terms"][1]["ref"] = 4.5;
  Scenario s;
  ASSERT_EQ(tools::parse_scenario(doc.dump(), s), "");
  planner::scenario::OncomingSpec<double, 150> g;
  ASSERT_EQ(tools::to_game_spec(s, 0.0, g), "");
  EXPECT_EQ(g.lanes[1].points[0](0), -3.0);
  EXPECT_EQ(g.x0(1), -20.0);
  EXPECT_EQ(planner::speed_reference(g, 1), 4.5);
  EXPECT_EQ(g.window[1].end, 0);
}

TEST(ScenarioFile, OptionalFieldsTakeTheirDocumentedDefaults) {
  json doc = dump_json("oncoming");
  for (const char* k : {"integrator", "substeps", "window_anchor", "state_regularisation",
                        "control_regularisation"})
    doc.erase(k);
  doc["players"][0].erase("model");
  doc["players"][0].erase("terms");
  doc["players"][0]["terms"] = json::array();
  doc["players"][1].erase("constraints");
  Scenario s;
  ASSERT_EQ(tools::parse_scenario(doc.dump(), s), "");
  EXPECT_EQ(s.discretisation.integrator, planner::Integrator::rk4);
  EXPECT_EQ(s.discretisation.substeps, 1);
  EXPECT_EQ(s.anchor, planner::WindowAnchor::relative);
  EXPECT_EQ(s.control_regularisation, 0.0);
  EXPECT_TRUE(s.players[0].terms.empty());
  EXPECT_TRUE(s.players[1].rows.empty());
}

TEST(ScenarioFile, UnknownFieldIsNamedWithItsPathAndTheAllowedOnes) {
  json doc = dump_json("oncoming");
  json& term = doc["players"][1]["terms"][0];
  term["wieght"] = term["weight"];
  term.erase("weight");
  EXPECT_EQ(error_of(doc),
            "players[1].terms[0]: unknown field \"wieght\" (allowed: kind, phase, other, "
            "state_index, weight, ref)");
}

TEST(ScenarioFile, MissingRequiredField) {
  json doc = dump_json("oncoming");
  doc["players"][0].erase("x0");
  EXPECT_EQ(error_of(doc), "players[0]: missing required field \"x0\"");
  doc = dump_json("oncoming");
  doc.erase("t_adv_s");
  EXPECT_EQ(error_of(doc), "(top level): missing required field \"t_adv_s\"");
}

TEST(ScenarioFile, WrongType) {
  json doc = dump_json("oncoming");
  doc["players"][0]["x0"][2] = "zero";
  EXPECT_EQ(error_of(doc), "players[0].x0[2]: expected a number, got string \"zero\"");
  doc = dump_json("oncoming");
  doc["players"][1]["terms"][2]["other"] = 0.5;
  EXPECT_EQ(error_of(doc), "players[1].terms[2].other: expected a whole number, got number 0.5");
  doc = dump_json("oncoming");
  doc["players"] = json::object();
  EXPECT_EQ(error_of(doc), "players: expected an array, got an object");
}

TEST(ScenarioFile, NonFiniteNumber) {
  std::string text = dump_text("oncoming");
  const std::string from = "\"dt_s\": 0.1";
  text.replace(text.find(from), from.size(), "\"dt_s\": 1e400");
  Scenario s;
  const std::string e = tools::parse_scenario(text, s);
  EXPECT_NE(e.find("not valid JSON: number overflow parsing '1e400'"), std::string::npos) << e;
  EXPECT_NE(e.find("numbers must be finite"), std::string::npos) << e;
}

TEST(ScenarioFile, NegativeWeights) {
  json doc = dump_json("oncoming");
  doc["players"][1]["terms"][1]["weight"] = -5;
  EXPECT_EQ(error_of(doc), "players[1].terms[1].weight: must be >= 0, got -5");
  doc = dump_json("oncoming");
  doc["players"][0]["input_weights"][1] = -0.5;
  EXPECT_EQ(error_of(doc), "players[0].input_weights[1]: must be >= 0, got -0.5");
}

// validate() needs R_ii + control_regularisation > 0 entry by entry; the
// loader names the entry instead of the planner's generic bad_parameter.
TEST(ScenarioFile, AZeroInputWeightNeedsControlRegularisation) {
  json doc = dump_json("oncoming");  // control_regularisation 0
  doc["players"][1]["input_weights"] = {50.0, 0.0};
  EXPECT_EQ(error_of(doc),
            "players[1].input_weights[1]: must be > 0 while control_regularisation is 0 (R_ii + "
            "control_regularisation must be positive for the player's best response to exist), "
            "got 0");
  doc["control_regularisation"] = 1e-3;
  Scenario s;
  ASSERT_EQ(tools::parse_scenario(doc.dump(), s), "");
  planner::scenario::OncomingSpec<double, 150> g;
  EXPECT_EQ(tools::to_game_spec(s, 0.0, g), "");
  doc = dump_json("intersection");  // control_regularisation 5
  doc["players"][2]["input_weights"] = {0.0, 0.0};
  ASSERT_EQ(tools::parse_scenario(doc.dump(), s), "");
  planner::scenario::IntersectionSpec<double, 150> h;
  EXPECT_EQ(tools::to_game_spec(s, 0.0, h), "");
}

// A proximity term acts only closer than d_prox: ref <= 0 would make it
// silently inert.
TEST(ScenarioFile, AProximityTermsDistanceMustBePositive) {
  json doc = dump_json("oncoming");
  json& term = doc["players"][1]["terms"][3];
  ASSERT_EQ(term["kind"], "proximity");
  term["ref"] = -5.0;
  EXPECT_EQ(error_of(doc), "players[1].terms[3].ref: must be > 0, got -5");
  term["ref"] = 0.0;
  EXPECT_EQ(error_of(doc), "players[1].terms[3].ref: must be > 0, got 0");
  term["ref"] = 0.5;
  EXPECT_EQ(error_of(doc), "");
  // Other refs keep their sign: a speed or heading reference may be negative.
  doc = dump_json("oncoming");
  doc["players"][1]["terms"][1]["ref"] = -1.0;
  EXPECT_EQ(error_of(doc), "");
}

TEST(ScenarioFile, SteeringBoundsStayShortOfTheTangentsSingularity) {
  for (int row : {4, 5}) {  // the ego's steer_min, steer_max
    json doc = dump_json("oncoming");
    json& bound = doc["players"][0]["constraints"][std::size_t(row)]["bound"];
    bound = 2.0;
    const std::string path = "players[0].constraints[" + std::to_string(row) + "].bound";
    EXPECT_EQ(error_of(doc),
              path +
                  ": a steering bound must be < pi/2 rad (1.57079632679, where tan(phi) is "
                  "singular), got 2");
    bound = 1.5707963267948966;
    EXPECT_EQ(error_of(doc),
              path +
                  ": a steering bound must be < pi/2 rad (1.57079632679, where tan(phi) is "
                  "singular), got 1.57079632679");
    bound = 1.5;
    EXPECT_EQ(error_of(doc), "");
  }
}

TEST(ScenarioFile, IndicesOutOfRange) {
  json doc = dump_json("oncoming");
  doc["players"][1]["terms"][2]["other"] = 2;
  EXPECT_EQ(
      error_of(doc),
      "players[1].terms[2].other: player 2 out of range (the oncoming game has players 0..1)");
  doc["players"][1]["terms"][2]["other"] = 1;
  EXPECT_EQ(error_of(doc), "players[1].terms[2].other: must be another player than its owner (1)");
  doc = dump_json("oncoming");
  doc["players"][0]["constraints"][0]["other"] = -1;
  EXPECT_EQ(error_of(doc),
            "players[0].constraints[0].other: player -1 out of range (the oncoming "
            "game has players 0..1)");
  doc = dump_json("intersection");
  doc["players"][2]["terms"][2]["state_index"] = 4;
  EXPECT_EQ(error_of(doc),
            "players[2].terms[2].state_index: 4 out of range (a unicycle4 state has "
            "indices 0..3: p_x m, p_y m, theta rad, v m/s)");
}

TEST(ScenarioFile, MoreThanTheCompiledCapacity) {
  json doc = dump_json("oncoming");  // terms 2 + 4 of 16, rows 6 + 5 of 12
  for (int t = 0; t < 14; ++t)
    doc["players"][0]["terms"].push_back({{"kind", "lane_centre"}, {"weight", 1.0}});
  EXPECT_EQ(error_of(doc),
            "players[1].terms[0]: one cost term too many: the compiled oncoming game "
            "holds 16 over all players");
  doc = dump_json("oncoming");
  doc["players"][1]["constraints"].push_back({{"kind", "speed_max"}, {"bound", 9.0}});
  EXPECT_EQ(error_of(doc), "");
  doc["players"][1]["constraints"].push_back({{"kind", "speed_max"}, {"bound", 8.0}});
  EXPECT_EQ(error_of(doc),
            "players[1].constraints[6]: one constraint too many: the compiled "
            "oncoming game holds 12 over all players");
  doc = dump_json("oncoming");
  json pts = json::array();
  for (int k = 0; k < 9; ++k) pts.push_back({1.5, -1000.0 + 10.0 * k});
  doc["players"][0]["lane"]["points_m"] = pts;
  EXPECT_EQ(error_of(doc),
            "players[0].lane.points_m: a lane needs 2..8 points (the compiled "
            "Polyline holds 8), got 9");
}

TEST(ScenarioFile, BadLanes) {
  json doc = dump_json("oncoming");
  doc["players"][0]["lane"]["points_m"] = {{1.5, -1000.0}};
  EXPECT_NE(error_of(doc).find("players[0].lane.points_m: a lane needs 2..8 points"),
            std::string::npos);
  doc["players"][0]["lane"]["points_m"] = {{1.5, -1000.0}, {1.5, -1000.0}};
  EXPECT_EQ(error_of(doc),
            "players[0].lane.points_m[1]: zero-length segment: the same point as "
            "players[0].lane.points_m[0]");
  doc["players"][0]["lane"]["points_m"] = {{1.5, -1000.0}, {1.5}};
  EXPECT_EQ(error_of(doc),
            "players[0].lane.points_m[1]: expected a point [x m, y m], got an array");
  doc = dump_json("oncoming");
  doc["players"][0]["lane"]["half_width_m"] = 0;
  EXPECT_EQ(error_of(doc), "players[0].lane.half_width_m: must be > 0, got 0");
}

// The planner solves a reversed lane like the right one (it sees only the
// distance to it); SIL's progress and lane keeping would run backwards.
TEST(ScenarioFile, ALaneAgainstThePlayersHeadingIsRejected) {
  json doc = dump_json("oncoming");
  doc["players"][0]["lane"]["points_m"] = {{1.5, 1000.0}, {1.5, -1000.0}};
  EXPECT_EQ(error_of(doc),
            "players[0].lane.points_m: the lane runs against the player's initial heading: at the "
            "point nearest players[0].x0 (1.5, -15) it points 180 degrees away from "
            "players[0].x0[2] = 0 rad (from +y); list the points in the direction of travel");
  doc = dump_json("oncoming");  // the oncoming car heads south (theta = pi)
  doc["players"][1]["lane"]["points_m"] = {{-1.5, -1000.0}, {-1.5, 1000.0}};
  EXPECT_NE(error_of(doc).find("players[1].lane.points_m: the lane runs against"),
            std::string::npos);
  doc = dump_json("intersection");  // the pedestrian walks east (theta = pi/2)
  doc["players"][2]["lane"]["points_m"] = {{1000.0, 16.0}, {-1000.0, 16.0}};
  EXPECT_NE(error_of(doc).find("players[2].lane.points_m: the lane runs against"),
            std::string::npos);
  // Across the lane is not against it; a little more than 90 degrees is.
  doc = dump_json("oncoming");
  doc["players"][0]["x0"][2] = 1.5707963267948966;
  EXPECT_EQ(error_of(doc), "");
  doc["players"][0]["x0"][2] = -1.5707963267948966;
  EXPECT_EQ(error_of(doc), "");
  doc["players"][0]["x0"][2] = 1.5707963267948966 + 0.1;
  EXPECT_NE(error_of(doc).find("it points 96 degrees away from players[0].x0[2] = 1.67079632679"),
            std::string::npos)
      << error_of(doc);
  // The direction counts where the player is, not at the lane's start: this
  // lane starts northward, far from the oncoming car, which it meets heading
  // south.
  doc = dump_json("oncoming");
  doc["players"][1]["lane"]["points_m"] = {{0.0, 50.0}, {-1.5, 100.0}, {-1.5, -1000.0}};
  EXPECT_EQ(error_of(doc), "");
  doc["players"][1]["x0"][0] = 1.0;  // now nearest the northward start (1.6 m from it)
  doc["players"][1]["x0"][1] = 70.0;
  EXPECT_NE(error_of(doc).find("players[1].lane.points_m: the lane runs against"),
            std::string::npos);
}

// The planner enforces the lane row's bound; SIL and the plots judge the run
// by the lane's half_width_m. The two must be one number.
TEST(ScenarioFile, ALaneRowsBoundIsTheLanesHalfWidth) {
  json doc = dump_json("oncoming");
  ASSERT_EQ(doc["players"][0]["constraints"][1]["kind"], "lane");
  doc["players"][0]["lane"]["half_width_m"] = 0.05;
  EXPECT_EQ(error_of(doc),
            "players[0].constraints[1].bound: a lane row's bound (d_lane 2.5 m) must equal "
            "players[0].lane.half_width_m (0.05 m): the planner enforces the row's bound, SIL's "
            "lane departures, the solution file and the plots use the lane's half width");
  doc = dump_json("intersection");
  doc["players"][2]["constraints"][0]["bound"] = 3.0;
  EXPECT_NE(error_of(doc).find("players[2].constraints[0].bound: a lane row's bound (d_lane 3 m) "
                               "must equal players[2].lane.half_width_m (2.5 m)"),
            std::string::npos)
      << error_of(doc);
  // Both changed together: the game's lane is 3 m wide for all.
  doc["players"][2]["lane"]["half_width_m"] = 3.0;
  Scenario s;
  ASSERT_EQ(tools::parse_scenario(doc.dump(), s), "");
  planner::scenario::IntersectionSpec<double, 150> g;
  ASSERT_EQ(tools::to_game_spec(s, 0.0, g), "");
  EXPECT_EQ(g.lanes[2].half_width_m, 3.0);
  // Without a lane row the half width only describes the lane.
  doc = dump_json("oncoming");
  doc["players"][1]["constraints"].erase(0);
  doc["players"][1]["lane"]["half_width_m"] = 1.75;
  EXPECT_EQ(error_of(doc), "");
}

TEST(ScenarioFile, WrongStateLength) {
  json doc = dump_json("intersection");
  doc["players"][2]["x0"] = {-11.0, 16.0, 1.57, 2.1, 0.0, 0.0};
  EXPECT_EQ(error_of(doc),
            "players[2].x0: a unicycle4 state has 4 entries (p_x m, p_y m, theta "
            "rad, v m/s), got 6");
  doc = dump_json("oncoming");
  doc["players"][0]["input_weights"] = {50.0};
  EXPECT_EQ(error_of(doc),
            "players[0].input_weights: a bicycle6 control has 2 entries (omega "
            "rad/s, j m/s^3), got 1");
}

TEST(ScenarioFile, UnknownEnumValuesListTheAllowedOnes) {
  json doc = dump_json("oncoming");
  doc["players"][0]["terms"][1]["kind"] = "sped";
  EXPECT_EQ(error_of(doc),
            "players[0].terms[1].kind: unknown value \"sped\" (allowed: "
            "lane_centre, speed, state_ref, proximity, adversarial)");
  doc = dump_json("oncoming");
  doc["players"][1]["terms"][2]["phase"] = "sometimes";
  EXPECT_EQ(error_of(doc),
            "players[1].terms[2].phase: unknown value \"sometimes\" (allowed: "
            "always, adversarial, cooperative)");
  doc = dump_json("oncoming");
  doc["players"][0]["constraints"][3]["kind"] = "speed_limit";
  EXPECT_EQ(error_of(doc),
            "players[0].constraints[3].kind: unknown value \"speed_limit\" (allowed: "
            "proximity, lane, speed_min, speed_max, steer_min, steer_max)");
  doc = dump_json("oncoming");
  doc["window_anchor"] = "world";
  EXPECT_EQ(error_of(doc), "window_anchor: unknown value \"world\" (allowed: relative, absolute)");
}

TEST(ScenarioFile, GameShapeMismatch) {
  json doc = dump_json("oncoming");
  doc["game"] = "intersection";
  EXPECT_EQ(error_of(doc),
            "players: the intersection game has 3 players (bicycle6, bicycle6, "
            "unicycle4), the file lists 2");
  doc["game"] = "merge";
  EXPECT_EQ(error_of(doc), "game: unknown game \"merge\" (compiled games: oncoming, intersection)");
  doc = dump_json("intersection");
  doc["players"][2]["model"] = "bicycle6";
  EXPECT_EQ(error_of(doc),
            "players[2].model: the intersection game has a unicycle4 as player 2, "
            "not \"bicycle6\"");
  doc = dump_json("intersection");
  doc["players"][2]["wheelbase_m"] = 4.0;
  EXPECT_EQ(error_of(doc),
            "players[2].wheelbase_m: only bicycle6 players have a wheelbase; this "
            "one is a unicycle4");
  doc = dump_json("intersection");
  doc["players"][2]["constraints"].push_back({{"kind", "steer_max"}, {"bound", 0.6}});
  EXPECT_EQ(error_of(doc),
            "players[2].constraints[3].kind: steer_max needs a steering angle; a "
            "unicycle4 has none");
  // A file of one game handed to a tool compiled for another.
  Scenario s;
  ASSERT_EQ(tools::parse_scenario(dump_text("intersection"), s), "");
  planner::scenario::OncomingSpec<double, 150> g;
  EXPECT_EQ(tools::to_game_spec(s, 0.0, g),
            "the file's game \"intersection\" has 3 players; this "
            "tool's compiled game has 2");
}

TEST(ScenarioFile, FieldsThatDoNotApplyToTheKind) {
  json doc = dump_json("oncoming");
  doc["players"][0]["terms"][0]["ref"] = 1.0;
  EXPECT_EQ(error_of(doc), "players[0].terms[0].ref: lane_centre terms have no ref");
  doc = dump_json("oncoming");
  doc["players"][0]["terms"][1]["other"] = 1;
  EXPECT_EQ(error_of(doc),
            "players[0].terms[1].other: only proximity and adversarial terms have another player");
  doc = dump_json("oncoming");
  doc["players"][1]["terms"][3].erase("other");
  EXPECT_EQ(error_of(doc), "players[1].terms[3]: missing required field \"other\"");
}

TEST(ScenarioFile, FileNotFoundAndNotJson) {
  Scenario s;
  EXPECT_EQ(tools::read_scenario_file("/nonexistent/oncoming.json", s),
            "cannot open the file (No such file or directory)");
  const std::string e = tools::parse_scenario("{\n  \"format\": \"vigil.scenario/1\",\n}\n", s);
  EXPECT_NE(e.find("not valid JSON (byte "), std::string::npos) << e;
  EXPECT_NE(e.find("line 3, column 1"), std::string::npos) << e;
  EXPECT_EQ(tools::parse_scenario("[1, 2]", s), "(top level): expected an object, got an array");
  json doc = dump_json("oncoming");
  doc["format"] = "vigil.solution/1";
  EXPECT_EQ(error_of(doc), "format: expected \"vigil.scenario/1\", got \"vigil.solution/1\"");
}

// The dump's text with `from` (which must occur) replaced by `to`: a
// json object cannot hold a key twice, so duplicates are edits of the text.
std::string edited_text(const char* game, const std::string& from, const std::string& to) {
  std::string text = dump_text(game);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(ScenarioFile, AKeyGivenTwiceInOneObjectIsNamedWithItsPath) {
  Scenario s;
  EXPECT_EQ(
      tools::parse_scenario(
          edited_text("oncoming", "\"t_adv_s\": 2.5,", "\"t_adv_s\": 2.5, \"t_adv_s\": 1.0,"), s),
      "(top level): field \"t_adv_s\" appears twice (JSON would keep the last)");
  // Nested: the second player's second term, past arrays and objects before it.
  EXPECT_EQ(tools::parse_scenario(edited_text("oncoming", "\"weight\": 5.0, \"ref\": 3.0}",
                                              "\"weight\": 5.0, \"ref\": 3.0, \"ref\": 4.0}"),
                                  s),
            "players[1].terms[1]: field \"ref\" appears twice (JSON would keep the last)");
  std::string text = dump_text("intersection");
  const std::string term = "{\"kind\": \"lane_centre\", \"weight\": 25.0}";
  const std::size_t last = text.rfind(term);
  ASSERT_NE(last, std::string::npos);
  text.replace(last, term.size(),
               "{\"kind\": \"lane_centre\", \"kind\": \"speed\", \"weight\": 25.0}");
  EXPECT_EQ(tools::parse_scenario(text, s),
            "players[2].terms[0]: field \"kind\" appears twice (JSON would keep the last)");
  // The same key in different objects is no duplicate.
  EXPECT_EQ(tools::parse_scenario(dump_text("intersection"), s), "");
}

TEST(ScenarioFile, NamesMustBeUniqueMuJoCoNames) {
  json doc = dump_json("oncoming");
  doc["players"][0]["name"] = "my car";
  EXPECT_EQ(error_of(doc),
            "players[0].name: \"my car\" must be letters, digits and _ (it names "
            "MuJoCo bodies)");
  doc["players"][0]["name"] = "oncoming";
  EXPECT_EQ(error_of(doc), "players[1].name: \"oncoming\" is used twice");
}

TEST(ScenarioFile, ThePlannersOwnValidationIsReported) {
  Scenario s;
  ASSERT_EQ(tools::parse_scenario(dump_text("oncoming"), s), "");
  planner::scenario::OncomingSpec<double, 150> g;
  EXPECT_EQ(tools::to_game_spec(s, 20.0, g),
            "the planner rejected the game (bad_window): t_adv_s = 20 s: the adversarial window "
            "must lie within the horizon [0, 15] s (150 steps of 0.1 s)");
}

}  // namespace
