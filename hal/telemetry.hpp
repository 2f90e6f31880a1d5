#pragma once
// What the planner loop tells the world, as plain fixed-size structs handed
// over by value (architecture.md: telemetry never blocks the loop). The
// vocabulary (modes, reasons, counters) lives here because producer and
// consumers share it, as PX4's message definitions do.
#include <array>
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/solve_codes.hpp"
#include "hal/vehicle_state.hpp"

namespace vigil::hal {

enum class Mode : std::uint8_t { init, ready, active, degraded, safe_stop };

// Why a cycle's input never reached the solver.
enum class RejectReason : std::uint8_t {
  read_failed,    // the source returned nothing
  agent_missing,  // fewer agents than the game has players
  not_valid,      // the source flagged a state invalid
  wrong_dim,      // state size does not match the player's model
  non_finite,     // NaN or Inf
  out_of_range,   // outside the physical envelope
  stale,          // measured longer ago than the staleness bound
  count_
};
inline constexpr int kRejectReasons = int(RejectReason::count_);

// Why a cycle's solved plan was not executed (PlannerLoop::refusal in
// firmware/planner_loop.hpp); the cycle then falls back to the plan it is
// executing.
enum class PlanRefusal : std::uint8_t {
  no_plan,              // no finite strategy: diverged, invalid input, or no iteration done
  body_clearance,       // the ego's body would close on another's benign prediction
  benign_clearance,     // unconverged, and inside its proximity rows of the benign prediction
  conduct,              // unconverged, and breaking the ego's own lane, speed or steering rows
  worse_than_fallback,  // unconverged or infeasible, and further outside than the executed plan
  count_
};
inline constexpr int kPlanRefusals = int(PlanRefusal::count_);

// Deadline accounting of the loop (ArduPilot PerfInfo, PX4 perf counters).
// Times in µs; "solve" is the solver call, "interval" is between cycle starts.
// The solve counters hold the deadline-bound solves only: INIT's start-up
// solve runs on its iteration budget with no deadline (its status still
// says `solved`), and its time would say nothing about the cycle's.
struct LoopCounters {
  std::uint32_t cycles = 0;
  std::uint32_t solves = 0;  // from READY on; INIT's solve is not among them
  std::uint32_t solve_us_min = 0;
  std::uint32_t solve_us_max = 0;
  std::uint64_t solve_us_sum = 0;  // mean = sum / solves
  std::uint32_t interval_us_min = 0;
  std::uint32_t interval_us_max = 0;
  std::uint32_t jitter_us_max = 0;  // max |interval - period|
  std::uint32_t overruns = 0;       // the solve was stopped by its deadline
  std::uint32_t slips = 0;          // cycle starts missed entirely (work ran past a whole period)
  std::uint32_t fallbacks = 0;      // cycles that kept executing the previous plan
  std::uint32_t infeasible_plans = 0;  // executed, flagged
  std::uint32_t rejected_inputs = 0;
  std::array<std::uint32_t, kRejectReasons> rejected_by_reason{};
  std::uint32_t command_ticks = 0;
  std::uint32_t command_late = 0;  // command ticks served more than one command period late
  std::uint32_t command_late_us_max = 0;
  std::uint32_t cold_restarts = 0;       // solves started cold: after an unconverged warm one, or
                                         // the warm strategy not followable from x_0 (warm_dropped)
  std::uint32_t commands_saturated = 0;  // command inputs clipped to the actuator limits
  std::uint32_t telemetry_drops = 0;     // frames the sink refused
  std::uint32_t mode_transitions = 0;
  std::uint32_t telemetry_down_cycles = 0;  // cycles whose status found the sink's link down
  std::uint32_t telemetry_lost = 0;  // frames the sink took, then could not deliver (frames_lost)
  // Command ticks whose state read failed or was rejected: they applied the
  // plan's feed-forward (in SAFE_STOP, the stop's dead reckoning).
  std::uint32_t tick_inputs_rejected = 0;
  std::array<std::uint32_t, kPlanRefusals> refused_by_reason{};  // solved plans not executed
};

struct StatusFrame {
  std::uint32_t seq = 0;
  Micros time_us = 0;  // cycle start
  Mode mode = Mode::init;
  SolveCode solve_status = SolveCode::converged;
  StopCode solve_stop = StopCode::none;  // what ended that solve
  // This cycle called the solver. When it did not (SAFE_STOP, a rejected
  // input), the solve fields below are the last solve's.
  bool solved = false;
  bool plan_fresh = false;  // this cycle's solve is being executed
  std::uint32_t solve_us = 0;
  std::uint16_t iterations = 0;
  double max_violation = 0;  // of the last solve's plan, executed or not (m, m/s, rad)
  std::uint8_t players = 0;
  std::array<double, kMaxAgents> cost{};  // J_i of the last solve's plan
  double min_separation_m = 0;            // measured, ego to nearest agent
  LoopCounters counters{};
};

enum class EventCode : std::uint8_t {
  mode_change,      // detail: new mode, from: old mode
  input_rejected,   // detail: RejectReason
  fallback,         // detail: consecutive fallback cycles
  overrun,          // detail: solve µs
  slip,             // detail: cycles missed
  infeasible_plan,  // detail: 0
  plan_refused      // detail: PlanRefusal
};

struct EventFrame {
  std::uint32_t seq = 0;
  Micros time_us = 0;
  EventCode code = EventCode::mode_change;
  Mode from = Mode::init;
  Mode mode = Mode::init;
  std::uint32_t detail = 0;
};

// Every agent's planned positions, downsampled to kPlanKnots knots spaced
// knot_dt_us apart from the plan's x_0, and the adversarial windows.
inline constexpr int kPlanKnots = 16;

struct AgentPlan {
  std::array<double, kPlanKnots> x_m{};
  std::array<double, kPlanKnots> y_m{};
  // Adversarial phase [begin, end) in s from the plan's x_0; empty when equal.
  double adv_begin_s = 0;
  double adv_end_s = 0;
};

struct TrajectoryFrame {
  std::uint32_t seq = 0;
  Micros time_us = 0;     // cycle start
  Micros plan_t0_us = 0;  // when the plan's x_0 was measured
  bool fresh = false;     // this cycle's solve; else the plan being executed
  std::uint8_t players = 0;
  std::uint8_t knots = 0;
  std::uint32_t knot_dt_us = 0;
  std::array<AgentPlan, kMaxAgents> agent{};
};

// What the loop read from its state source this cycle, before validation.
struct StatesFrame {
  std::uint32_t seq = 0;
  Micros time_us = 0;  // cycle start
  VehicleStates states{};
};

class TelemetrySink {
 public:
  // Never blocks. False when the frame was dropped; the loop counts it.
  virtual bool publish(const StatusFrame& frame) = 0;
  virtual bool publish(const EventFrame& frame) = 0;
  // Sinks without a use for plans or measured states take them silently.
  virtual bool publish(const TrajectoryFrame&) { return true; }
  virtual bool publish(const StatesFrame&) { return true; }
  // False while the link behind the sink cannot deliver anything (never
  // started, or failed); the loop counts such cycles in its status.
  virtual bool link_up() const { return true; }
  // Frames publish() took that the link then failed to deliver (a write
  // that failed or timed out behind the ring), which its return value
  // could not say; the loop copies the count into its status.
  virtual std::uint64_t frames_lost() const { return 0; }

 protected:
  ~TelemetrySink() = default;
};

constexpr const char* to_string(Mode m) {
  switch (m) {
    case Mode::init:
      return "INIT";
    case Mode::ready:
      return "READY";
    case Mode::active:
      return "ACTIVE";
    case Mode::degraded:
      return "DEGRADED";
    case Mode::safe_stop:
      return "SAFE_STOP";
  }
  return "?";
}

constexpr const char* to_string(RejectReason r) {
  switch (r) {
    case RejectReason::read_failed:
      return "read_failed";
    case RejectReason::agent_missing:
      return "agent_missing";
    case RejectReason::not_valid:
      return "not_valid";
    case RejectReason::wrong_dim:
      return "wrong_dim";
    case RejectReason::non_finite:
      return "non_finite";
    case RejectReason::out_of_range:
      return "out_of_range";
    case RejectReason::stale:
      return "stale";
    case RejectReason::count_:
      break;
  }
  return "?";
}

constexpr const char* to_string(PlanRefusal r) {
  switch (r) {
    case PlanRefusal::no_plan:
      return "no_plan";
    case PlanRefusal::body_clearance:
      return "body_clearance";
    case PlanRefusal::benign_clearance:
      return "benign_clearance";
    case PlanRefusal::conduct:
      return "conduct";
    case PlanRefusal::worse_than_fallback:
      return "worse_than_fallback";
    case PlanRefusal::count_:
      break;
  }
  return "?";
}

}  // namespace vigil::hal
