#include "hal/dds/monitor/record.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hal/dds/monitor/monitor_state.hpp"
#include "hal/solve_codes.hpp"

namespace vigil::monitor {

using json = nlohmann::json;

namespace {

// JSON has no NaN or Inf and nlohmann writes them as null: say so once here,
// where the one infinite value the link carries on purpose is handled.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The sample's own counts are not trusted as bounds: a bad sample must not
// make the record read past its arrays.
int bounded(int n, int max) { return n < 0 ? 0 : n > max ? max : n; }

}  // namespace

std::string record_line(const vigil_telemetry_PlannerStatus& s, double rx_s) {
  const vigil_telemetry_LoopCounters& c = s.counters;
  // The solver's max violation is +inf when the solve returned no plan;
  // then the costs are not a plan's either (the solver leaves them 0).
  const bool returned_plan = std::isfinite(s.max_violation);
  json cost = nullptr;
  if (returned_plan) {
    cost = json::array();
    for (int i = 0; i < bounded(s.players, vigil_telemetry_kMaxAgents); ++i)
      cost.push_back(number(s.cost[i]));
  }
  json j = {{"topic", "status"},
            {"rx_s", rx_s},
            {"seq", s.seq},
            {"time_us", s.time_us},
            {"mode", mode_name(s.mode)},
            {"solve_status", hal::to_string(hal::SolveCode(s.solve_status))},
            {"solve_stop", hal::to_string(hal::StopCode(s.solve_stop))},
            {"solved", s.solved},
            {"plan_fresh", s.plan_fresh},
            {"solve_us", s.solve_us},
            {"iterations", s.iterations},
            {"returned_plan", returned_plan},
            {"max_violation", number(s.max_violation)},
            {"cost", cost},
            {"min_separation_m", number(s.min_separation_m)}};
  j["counters"] = {
      {"cycles", c.cycles},
      {"solves", c.solves},
      {"solve_us_min", c.solve_us_min},
      {"solve_us_max", c.solve_us_max},
      {"solve_us_sum", c.solve_us_sum},
      {"interval_us_min", c.interval_us_min},
      {"interval_us_max", c.interval_us_max},
      {"jitter_us_max", c.jitter_us_max},
      {"overruns", c.overruns},
      {"slips", c.slips},
      {"fallbacks", c.fallbacks},
      {"infeasible_plans", c.infeasible_plans},
      {"rejected_inputs", c.rejected_inputs},
      {"rejected_by_reason", std::vector<std::uint32_t>(std::begin(c.rejected_by_reason),
                                                        std::end(c.rejected_by_reason))},
      {"command_ticks", c.command_ticks},
      {"command_late", c.command_late},
      {"command_late_us_max", c.command_late_us_max},
      {"cold_restarts", c.cold_restarts},
      {"commands_saturated", c.commands_saturated},
      {"telemetry_drops", c.telemetry_drops},
      {"mode_transitions", c.mode_transitions},
      {"telemetry_down_cycles", c.telemetry_down_cycles},
      {"telemetry_lost", c.telemetry_lost},
      {"tick_inputs_rejected", c.tick_inputs_rejected},
      {"refused_by_reason",
       std::vector<std::uint32_t>(std::begin(c.refused_by_reason), std::end(c.refused_by_reason))}};
  return j.dump();
}

std::string record_line(const vigil_telemetry_Event& e, double rx_s) {
  return json{{"topic", "event"},
              {"rx_s", rx_s},
              {"seq", e.seq},
              {"time_us", e.time_us},
              {"code", event_name(e.code)},
              {"from", mode_name(e.from_mode)},
              {"mode", mode_name(e.mode)},
              {"detail", e.detail},
              {"what", event_detail(e)}}
      .dump();
}

std::string record_line(const vigil_telemetry_PlannedTrajectory& p, double rx_s) {
  json agents = json::array();
  const int knots = bounded(p.knots, vigil_telemetry_kPlanKnots);
  for (int i = 0; i < bounded(p.players, vigil_telemetry_kMaxAgents); ++i) {
    const vigil_telemetry_AgentPlan& a = p.agent[i];
    agents.push_back({{"x_m", std::vector<double>(a.x_m, a.x_m + knots)},
                      {"y_m", std::vector<double>(a.y_m, a.y_m + knots)},
                      {"adv_s", {a.adv_begin_s, a.adv_end_s}}});
  }
  return json{{"topic", "plan"},
              {"rx_s", rx_s},
              {"seq", p.seq},
              {"time_us", p.time_us},
              {"plan_t0_us", p.plan_t0_us},
              {"fresh", p.fresh},
              {"knot_dt_us", p.knot_dt_us},
              {"agents", agents}}
      .dump();
}

std::string record_line(const vigil_telemetry_VehicleState& v, double rx_s) {
  json agents = json::array();
  for (int i = 0; i < bounded(v.count, vigil_telemetry_kMaxAgents); ++i) {
    const vigil_telemetry_AgentState& a = v.agent[i];
    const int dim = bounded(a.dim, vigil_telemetry_kMaxAgentStates);
    // States as read, before validation: a NaN the loop rejected is null.
    agents.push_back(
        {{"stamp_us", a.stamp_us}, {"valid", a.valid}, {"x", std::vector<double>(a.x, a.x + dim)}});
  }
  return json{{"topic", "states"},
              {"rx_s", rx_s},
              {"seq", v.seq},
              {"time_us", v.time_us},
              {"agents", agents}}
      .dump();
}

std::string gap_line(const char* topic, std::uint32_t missing, std::uint32_t before_seq,
                     double rx_s) {
  return json{{"topic", "gap"},
              {"rx_s", rx_s},
              {"of", topic},
              {"missing", missing},
              {"before_seq", before_seq}}
      .dump();
}

}  // namespace vigil::monitor
