#include "hal/dds/messages.hpp"

namespace vigil::hal::dds {

static_assert(vigil_telemetry_kMaxAgents == kMaxAgents);
static_assert(vigil_telemetry_kMaxAgentStates == kMaxAgentStates);
static_assert(vigil_telemetry_kPlanKnots == kPlanKnots);
static_assert(vigil_telemetry_kRejectReasons == kRejectReasons);
static_assert(vigil_telemetry_kPlanRefusals == kPlanRefusals);
static_assert(int(vigil_telemetry_MODE_SAFE_STOP) == int(Mode::safe_stop));
static_assert(int(vigil_telemetry_EVENT_PLAN_REFUSED) == int(EventCode::plan_refused));

namespace {

void to_message(const LoopCounters& in, vigil_telemetry_LoopCounters& out) {
  out.cycles = in.cycles;
  out.solves = in.solves;
  out.solve_us_min = in.solve_us_min;
  out.solve_us_max = in.solve_us_max;
  out.solve_us_sum = in.solve_us_sum;
  out.interval_us_min = in.interval_us_min;
  out.interval_us_max = in.interval_us_max;
  out.jitter_us_max = in.jitter_us_max;
  out.overruns = in.overruns;
  out.slips = in.slips;
  out.fallbacks = in.fallbacks;
  out.infeasible_plans = in.infeasible_plans;
  out.rejected_inputs = in.rejected_inputs;
  for (int r = 0; r < kRejectReasons; ++r) out.rejected_by_reason[r] = in.rejected_by_reason[r];
  out.command_ticks = in.command_ticks;
  out.command_late = in.command_late;
  out.command_late_us_max = in.command_late_us_max;
  out.cold_restarts = in.cold_restarts;
  out.commands_saturated = in.commands_saturated;
  out.telemetry_drops = in.telemetry_drops;
  out.mode_transitions = in.mode_transitions;
  out.telemetry_down_cycles = in.telemetry_down_cycles;
  out.telemetry_lost = in.telemetry_lost;
  out.tick_inputs_rejected = in.tick_inputs_rejected;
  for (int r = 0; r < kPlanRefusals; ++r) out.refused_by_reason[r] = in.refused_by_reason[r];
}

vigil_telemetry_Mode mode_of(Mode m) { return vigil_telemetry_Mode(int(m)); }

}  // namespace

void to_message(const StatusFrame& in, vigil_telemetry_PlannerStatus& out) {
  out.seq = in.seq;
  out.time_us = in.time_us;
  out.mode = mode_of(in.mode);
  out.solve_status = std::uint8_t(in.solve_status);
  out.solve_stop = std::uint8_t(in.solve_stop);
  out.solved = in.solved;
  out.plan_fresh = in.plan_fresh;
  out.solve_us = in.solve_us;
  out.iterations = in.iterations;
  out.max_violation = in.max_violation;
  out.players = in.players;
  for (int i = 0; i < kMaxAgents; ++i) out.cost[i] = in.cost[i];
  out.min_separation_m = in.min_separation_m;
  to_message(in.counters, out.counters);
}

void to_message(const EventFrame& in, vigil_telemetry_Event& out) {
  out.seq = in.seq;
  out.time_us = in.time_us;
  out.code = vigil_telemetry_EventCode(int(in.code));
  out.from_mode = mode_of(in.from);
  out.mode = mode_of(in.mode);
  out.detail = in.detail;
}

void to_message(const TrajectoryFrame& in, vigil_telemetry_PlannedTrajectory& out) {
  out.seq = in.seq;
  out.time_us = in.time_us;
  out.plan_t0_us = in.plan_t0_us;
  out.fresh = in.fresh;
  out.players = in.players;
  out.knots = in.knots;
  out.knot_dt_us = in.knot_dt_us;
  for (int i = 0; i < kMaxAgents; ++i) {
    for (int n = 0; n < kPlanKnots; ++n) {
      out.agent[i].x_m[n] = in.agent[i].x_m[n];
      out.agent[i].y_m[n] = in.agent[i].y_m[n];
    }
    out.agent[i].adv_begin_s = in.agent[i].adv_begin_s;
    out.agent[i].adv_end_s = in.agent[i].adv_end_s;
  }
}

void to_message(const StatesFrame& in, vigil_telemetry_VehicleState& out) {
  out.seq = in.seq;
  out.time_us = in.time_us;
  out.count = in.states.count;
  for (int i = 0; i < kMaxAgents; ++i) {
    const AgentState& a = in.states.agent[i];
    out.agent[i].stamp_us = a.stamp_us;
    out.agent[i].valid = a.valid;
    out.agent[i].dim = a.dim;
    for (int s = 0; s < kMaxAgentStates; ++s) out.agent[i].x[s] = a.x[s];
  }
}

}  // namespace vigil::hal::dds
