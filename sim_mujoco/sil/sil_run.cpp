#include "sim_mujoco/sil/sil_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include <unistd.h>

#include "firmware/planner_loop.hpp"
#include "hal/dds/telemetry_link.hpp"
#include "hal/posix/posix_clock.hpp"
#include "hal/software_watchdog.hpp"
#include "hal/tee_telemetry.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/tools/scenario_file.hpp"
#include "sim_mujoco/sil/recording_telemetry.hpp"
#include "sim_mujoco/sil/sil_metrics.hpp"
#include "sim_mujoco/sil/sim_hal.hpp"

namespace vigil::sim {
namespace {

using json = nlohmann::json;

template <typename Spec>
WorldSpec world_of(const Spec& spec) {
  using P = typename Spec::P;
  WorldSpec w;
  planner::static_for<P::N>([&](auto I) {
    constexpr int i = I, o = P::state_offset[i];
    const std::string name = spec.names[i] ? spec.names[i] : ("agent" + std::to_string(i));
    if constexpr (P::state_dim[i] == 6) {
      CarSpec c;
      c.name = name;
      for (int s = 0; s < 6; ++s) c.x0[s] = double(spec.x0(o + s));
      w.cars.push_back(c);
    } else {
      PedestrianSpec p;
      p.name = name;
      for (int s = 0; s < 4; ++s) p.x0[s] = double(spec.x0(o + s));
      w.pedestrians.push_back(p);
    }
  });
  for (int i = 0; i < P::N; ++i) {
    Marking m;
    for (int k = 0; k < spec.lanes[i].count; ++k)
      m.points.push_back({double(spec.lanes[i].points[k](0)), double(spec.lanes[i].points[k](1))});
    w.markings.push_back(m);
  }
  return w;
}

// The world runs in double whatever the planner's Scalar.
template <typename Lane>
planner::Polyline<double> in_double(const Lane& in) {
  planner::Polyline<double> lane;
  lane.count = in.count;
  lane.half_width_m = double(in.half_width_m);
  for (int k = 0; k < lane.count; ++k) lane.points[k] = in.points[k].template cast<double>();
  return lane;
}

// A cycle is one replan period whatever the game's step, and the warm start
// moves on by whole steps: a file's dt_s must divide the period. The loop
// refuses it too, but without naming the file or dt_s.
std::string dt_problem(double dt_s) {
  const firmware::LoopConfig cfg{};
  if (firmware::check(cfg, dt_s) != firmware::ConfigError::command_not_divisor ||
      cfg.replan_period_us % cfg.command_period_us != 0)
    return "";
  char why[160];
  std::snprintf(why, sizeof why,
                "dt_s %g s does not divide the loop's replan period of %g s (a cycle must be a "
                "whole number of planner steps)",
                dt_s, double(cfg.replan_period_us) * 1e-6);
  return why;
}

// The file's game at T_adv t_adv_s as the loop will run it; empty or why not.
template <typename Spec>
std::string to_run_spec(const tools::Scenario& file, double t_adv_s, Spec& spec) {
  std::string why = tools::to_game_spec(file, t_adv_s, spec);
  return why.empty() ? dt_problem(double(spec.dt_s)) : why;
}

template <typename Spec>
int run(const SilOptions& o, const Spec& spec, const std::string& models_dir,
        firmware::PlannerLoop<Spec>& loop) {
  using P = typename Spec::P;
  const firmware::LoopConfig cfg{};
  std::string error;
  std::unique_ptr<World> world = World::build(world_of(spec), models_dir, error);
  if (!world) {
    std::fprintf(stderr, "vigil-sil: cannot build the MuJoCo world: %s\n", error.c_str());
    return 2;
  }
  // The MuJoCo car is compiled with one wheelbase; a file may give the
  // planner's model another, which the simulated car then does not have.
  int car_index = 0;
  planner::static_for<P::N>([&](auto I) {
    if constexpr (P::has_steering[I]) {
      const double planned = double(std::get<I>(spec.models).wheelbase_m);
      const int car = car_index++;
      if (std::fabs(planned - world->wheelbase_m(car)) > 1e-9)
        std::fprintf(stderr,
                     "vigil-sil: note: %s's planned wheelbase %.3f m differs from the "
                     "simulated car's %.3f m\n",
                     world->car_name(car).c_str(), planned, world->wheelbase_m(car));
    }
  });
  std::vector<ReplaySample> replay;
  if (o.behaviour == Behaviour::replay && !load_replay(o.replay_file, replay, error)) {
    std::fprintf(stderr, "vigil-sil: %s\n", error.c_str());
    return 2;
  }
  std::vector<AgentController> controllers;
  for (int i = 1; i < P::N; ++i) {
    controllers.emplace_back(o.behaviour, in_double(spec.lanes[i]),
                             double(planner::speed_reference(spec, i)), draw_lapse(o.seed, i),
                             o.behaviour == Behaviour::replay ? &replay : nullptr);
  }
  SimDriver driver(*world, std::move(controllers));
  hal::posix::PosixClock stopwatch;
  LockstepClock clock(driver, &stopwatch, o.compute_scale);
  SimStates states(driver, o.sensors);
  SimActuator actuator(driver);
  // INIT's cycle, which in lockstep takes no simulated time, and then one a
  // replan period for --duration (a whole number of them, sil_options.cpp).
  const int cycles = 1 + int(std::lround(o.duration_s * 1e6 / double(cfg.replan_period_us)));
  RecordingTelemetry telemetry(std::size_t(cycles) + 8, 4096);
  hal::dds::TelemetryLink link;
  if (o.telemetry && !link.open("vigil-sil", o.domain)) return 2;
  hal::TeeTelemetry tee(telemetry, link.sink());
  hal::SoftwareWatchdog watchdog(clock, 200000);
  // Paced, solves are timed on the simulated clock: what the ECU would take.
  const firmware::Hal hal{clock, states,   actuator,
                          tee,   watchdog, clock.paced() ? nullptr : &stopwatch};

  // Metrics at every physics step.
  const planner::Polyline<double> ego_lane = in_double(spec.lanes[0]);
  RunMetrics m;
  const Footprint car;
  // The simulated car's, which a scenario file's planned wheelbase need not be.
  const double ego_wheelbase_m = world->wheelbase_m(0);
  double ego_speed_before_m_s = 0;  // at the previous physics step
  driver.add_observer([&] {
    double ego[6];
    world->car_state(0, ego);
    const double t_s = double(driver.time_us()) * 1e-6;
    double sep = 1e30;
    for (int a = 1; a < driver.agents(); ++a) {
      double x[6];
      int dim = 0;
      driver.truth(a, x, dim);
      sep = std::min(sep, std::hypot(x[0] - ego[0], x[1] - ego[1]));
      const bool hit = dim == 6 ? boxes_overlap(ego, x, car) || world->cars_touch(0, a)
                                : point_to_box_m(ego, x[0], x[1], car) < 0.3;
      if (hit && !m.collision) {
        m.collision = true;
        m.collision_time_s = t_s;
        // The step's contact impulse is already in this step's speed.
        m.ego_speed_at_collision_m_s = std::fabs(ego_speed_before_m_s);
      }
    }
    ego_speed_before_m_s = ego[3];
    if (sep < m.min_separation_m) {
      m.min_separation_m = sep;
      m.min_separation_time_s = t_s;
    }
    record_ego_step(m, {planner::control::lane_error(ego_lane, ego[0], ego[1], ego[2]).lateral_m,
                        ego_lane.half_width_m, ego[3], ego[4], ego_wheelbase_m,
                        driver.last_command().jerk_m_s3});
  });

  if (loop.init(hal, spec, cfg) != firmware::PlannerLoop<Spec>::InitError::none) {
    std::fprintf(stderr, "vigil-sil: the loop refused its configuration: %s\n",
                 firmware::to_string(loop.config_error()));
    return 2;
  }
  std::error_code made;
  std::filesystem::create_directories(o.out_dir, made);
  if (made) {
    std::fprintf(stderr, "vigil-sil: cannot create the output folder %s: %s\n", o.out_dir.c_str(),
                 made.message().c_str());
    return 2;
  }
  std::ofstream log(o.out_dir + "/log.jsonl");
  if (!log) {
    std::fprintf(stderr, "vigil-sil: cannot write %s/log.jsonl\n", o.out_dir.c_str());
    return 2;
  }
  double ego0[6];
  world->car_state(0, ego0);
  std::vector<double> solve_ms;
  json solve_stops = json::object();  // what ended the cycles' solves, by reason
  const auto wall_start = std::chrono::steady_clock::now();
  const bool tty = isatty(STDERR_FILENO) != 0;
  for (int c = 0; c < cycles; ++c) {
    loop.run_cycle();
    if (o.telemetry && !clock.paced()) link.wait_drained(50);
    const auto& st = loop.last_stats();
    // A cycle without a solve (SAFE_STOP, a rejected input) still holds the
    // last solve's numbers; they are that solve's, counted once.
    const bool solved = loop.solved_this_cycle();
    if (solved) solve_ms.push_back(loop.last_solve_us() * 1e-3);
    json line;
    line["t"] = double(clock.now_us()) * 1e-6;
    json agents = json::array();
    // Of the states this line logs: the first line comes before any physics
    // step, when the metrics have seen none.
    double ego[6] = {}, separation_m = 1e30;
    for (int a = 0; a < driver.agents(); ++a) {
      double x[6];
      int dim = 0;
      driver.truth(a, x, dim);
      agents.push_back(std::vector<double>(x, x + dim));
      if (a == 0) std::copy(x, x + 6, ego);
      if (a > 0) separation_m = std::min(separation_m, std::hypot(x[0] - ego[0], x[1] - ego[1]));
    }
    line["agents"] = agents;
    const hal::Command& cmd = driver.last_command();
    line["command"] = {cmd.steer_rate_rad_s, cmd.jerk_m_s3};
    line["safe_stop"] = cmd.safe_stop;
    line["mode"] = hal::to_string(loop.mode());
    line["solved"] = solved;
    if (solved) {
      line["solve_ms"] = loop.last_solve_us() * 1e-3;
      line["iterations"] = st.iterations;
      line["status"] = planner::to_string(loop.last_status());
      const char* stop = planner::to_string(st.stop);
      line["stop"] = stop;
      solve_stops[stop] = solve_stops.value(stop, 0) + 1;
      line["max_violation"] = double(st.max_violation);
    } else {
      for (const char* key : {"solve_ms", "iterations", "status", "stop", "max_violation"})
        line[key] = nullptr;
    }
    line["separation_m"] = separation_m;
    log << line.dump() << '\n';
    if (!o.quiet && c > 0 && c % 10 == 0) {  // every 10 cycles (1 s) after INIT's
      // On a terminal one line, rewritten; into a file or a pipe, a line each.
      char solve[16] = "none";
      if (solved) std::snprintf(solve, sizeof solve, "%.2f ms", loop.last_solve_us() * 1e-3);
      std::fprintf(stderr, "%svigil-sil: t=%5.1f/%.1f s mode=%-9s sep_min=%6.2f m solve=%9s%s%s",
                   tty ? "\r" : "", double(clock.now_us()) * 1e-6, o.duration_s,
                   hal::to_string(loop.mode()), m.min_separation_m, solve,
                   m.collision ? " COLLISION" : "", tty ? "" : "\n");
      std::fflush(stderr);
    }
  }
  // A cycle serves its command ticks up to the next cycle's start; the last
  // tick's command holds for its period, to the end of the last cycle (in
  // lockstep --duration).
  clock.sleep_until_us(driver.last_command().stamp_us + cfg.command_period_us);
  if (!o.quiet && tty) std::fprintf(stderr, "\n");
  link.close(loop.counters());
  if (!log.flush()) {  // a full disk shows here, not at the first line
    std::fprintf(stderr, "vigil-sil: cannot write %s/log.jsonl\n", o.out_dir.c_str());
    return 2;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  double ego_end[6];
  world->car_state(0, ego_end);
  const hal::LoopCounters& k = loop.counters();
  json summary;
  summary["scenario"] = o.scenario;
  if (!o.scenario_file.empty()) summary["scenario_file"] = o.scenario_file;
  summary["t_adv_s"] = o.t_adv_s;
  summary["behavior"] = to_string(o.behaviour);
  summary["compute_scale"] = o.compute_scale;
  summary["seed"] = o.seed;
  summary["duration_s"] = o.duration_s;
  summary["simulated_s"] = double(driver.time_us()) / 1e6;  // the world's time at the end
  summary["collision"] = m.collision;
  summary["collision_time_s"] = m.collision_time_s;
  summary["ego_speed_at_collision_m_s"] = m.ego_speed_at_collision_m_s;
  summary["min_separation_m"] = m.min_separation_m;
  summary["min_separation_time_s"] = m.min_separation_time_s;
  summary["lane_departures"] = m.lane_departures;
  summary["max_lateral_offset_m"] = m.max_lateral_offset_m;
  summary["progress_m"] = progress_m(ego_lane, ego0, ego_end);
  summary["peak_jerk_m_s3"] = m.peak_jerk_m_s3;
  summary["peak_lateral_accel_m_s2"] = m.peak_lateral_accel_m_s2;
  summary["solve_ms"] = {{"p50", percentile(solve_ms, 0.5)},
                         {"p99", percentile(solve_ms, 0.99)},
                         {"max", percentile(solve_ms, 1.0)}};
  // Lockstep time stands still while the loop computes, so no solve misses
  // its deadline in SIL; what a real-time target would have overrun shows here.
  const double budget_ms = double(cfg.solve_budget_us) * 1e-3;
  summary["solves"] = solve_ms.size();
  summary["solves_over_budget"] =
      std::count_if(solve_ms.begin(), solve_ms.end(), [&](double v) { return v > budget_ms; });
  summary["solve_stops"] = solve_stops;
  summary["cold_restarts"] = k.cold_restarts;
  summary["commands_saturated"] = k.commands_saturated;
  summary["overruns"] = k.overruns;
  summary["fallbacks"] = k.fallbacks;
  summary["rejected_inputs"] = k.rejected_inputs;
  summary["infeasible_plans"] = k.infeasible_plans;
  json refused = json::object();  // solved plans not executed, by why (hal::PlanRefusal)
  for (int r = 0; r < hal::kPlanRefusals; ++r)
    refused[hal::to_string(hal::PlanRefusal(r))] = k.refused_by_reason[r];
  summary["refused_plans"] = refused;
  summary["telemetry"] = o.telemetry;
  summary["telemetry_drops"] = k.telemetry_drops;
  summary["telemetry_down_cycles"] = k.telemetry_down_cycles;
  summary["telemetry_lost"] = k.telemetry_lost;
  summary["tick_inputs_rejected"] = k.tick_inputs_rejected;
  summary["final_mode"] = hal::to_string(loop.mode());
  json lanes = json::array();
  for (const Marking& mk : world_of(spec).markings) lanes.push_back(mk.points);
  summary["lanes"] = lanes;
  summary["lane_half_width_m"] = ego_lane.half_width_m;
  json transitions = json::array();
  for (const hal::EventFrame& e : telemetry.events())
    if (e.code == hal::EventCode::mode_change)
      transitions.push_back({{"t", double(e.time_us) * 1e-6},
                             {"from", hal::to_string(e.from)},
                             {"to", hal::to_string(e.mode)}});
  summary["mode_transitions"] = transitions;
  summary["sensor_dropouts"] = states.dropouts();
  summary["sensor_nan_reads"] = states.nan_reads();
  summary["wall_time_s"] = wall_s;
  summary["cycles"] = k.cycles;
  std::ofstream summary_file(o.out_dir + "/summary.json");
  if (!(summary_file << summary.dump(2) << '\n') || !summary_file.flush()) {
    std::fprintf(stderr, "vigil-sil: cannot write %s/summary.json\n", o.out_dir.c_str());
    return 2;
  }
  if (!o.quiet)
    std::printf(
        "vigil-sil: %s %s T_adv=%g s seed=%llu: %s, min separation %.2f m, %s, "
        "%.1fx real time -> %s\n",
        o.scenario.c_str(), to_string(o.behaviour), o.t_adv_s, (unsigned long long)o.seed,
        m.collision ? "COLLISION" : "no collision", m.min_separation_m, hal::to_string(loop.mode()),
        o.duration_s / wall_s, o.out_dir.c_str());
  return 0;
}

firmware::PlannerLoop<planner::scenario::OncomingSpec<double, 150>> g_oncoming;
firmware::PlannerLoop<planner::scenario::IntersectionSpec<double, 150>> g_intersection;

// The file's game, of the compiled ones, as the loop will run it at
// t_adv_s, handed to use(spec, loop) with that game's loop object; empty,
// or why the file cannot run.
template <typename Use>
std::string with_file_game(const tools::Scenario& file, double t_adv_s, Use&& use) {
  std::string why;
  if (file.game == "intersection") {
    planner::scenario::IntersectionSpec<double, 150> spec;
    why = to_run_spec(file, t_adv_s, spec);
    if (why.empty()) use(spec, g_intersection);
  } else {
    planner::scenario::OncomingSpec<double, 150> spec;
    why = to_run_spec(file, t_adv_s, spec);
    if (why.empty()) use(spec, g_oncoming);
  }
  return why;
}

// A scenario file of one of the compiled games, checked before anything is
// written; the file's t_adv_s holds unless --t-adv was given.
int run_file(const SilOptions& o, const std::string& models_dir) {
  tools::Scenario file;  // the specs' names point into it for the whole run
  std::string why = tools::read_scenario_file(o.scenario_file, file);
  SilOptions run_options = o;
  run_options.scenario = file.game;
  if (!o.t_adv_given) run_options.t_adv_s = file.t_adv_s;
  int status = 2;
  if (why.empty())
    why = with_file_game(file, run_options.t_adv_s, [&](const auto& spec, auto& loop) {
      status = run(run_options, spec, models_dir, loop);
    });
  if (why.empty()) return status;
  std::fprintf(stderr, "vigil-sil: scenario file %s: %s\n", o.scenario_file.c_str(), why.c_str());
  return 2;
}

}  // namespace

std::string check_run_inputs(const SilOptions& o) {
  if (!o.scenario_file.empty()) {
    tools::Scenario file;
    std::string why = tools::read_scenario_file(o.scenario_file, file);
    const double t_adv_s = o.t_adv_given ? o.t_adv_s : file.t_adv_s;
    if (why.empty()) why = with_file_game(file, t_adv_s, [](const auto&, auto&) {});
    if (!why.empty()) return "scenario file " + o.scenario_file + ": " + why;
  }
  if (o.behaviour == Behaviour::replay) {
    if (o.replay_file.empty()) return "--behavior replay needs --replay FILE.csv (lines t,x,y,v)";
    std::vector<ReplaySample> replay;
    std::string error;
    if (!load_replay(o.replay_file, replay, error)) return error;
  }
  return "";
}

int run_sil(const SilOptions& o, const std::string& models_dir) {
  if (!o.scenario_file.empty()) return run_file(o, models_dir);
  const int steps = planner::steps_before(o.t_adv_s, 0.1);
  if (o.scenario == "intersection")
    return run(o, planner::scenario::intersection<double, 150>(steps), models_dir, g_intersection);
  return run(o, planner::scenario::oncoming<double, 150>(steps), models_dir, g_oncoming);
}

}  // namespace vigil::sim
