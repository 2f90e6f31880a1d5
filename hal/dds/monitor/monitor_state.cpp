#include "hal/dds/monitor/monitor_state.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <iterator>

#include "hal/solve_codes.hpp"
#include "hal/telemetry.hpp"

namespace vigil::monitor {
namespace {

constexpr std::size_t kRecent = 50;  // statuses the cycle rate is measured over
constexpr std::size_t kEvents = 8;   // events the view lists

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

}  // namespace

const char* mode_name(int mode) {
  return mode >= 0 && mode <= int(hal::Mode::safe_stop) ? hal::to_string(hal::Mode(mode)) : "?";
}

const char* event_name(int code) {
  static const char* const names[] = {"mode_change", "input_rejected",  "fallback",    "overrun",
                                      "slip",        "infeasible_plan", "plan_refused"};
  return code >= 0 && code < int(std::size(names)) ? names[code] : "?";
}

std::string event_detail(const vigil_telemetry_Event& e) {
  switch (e.code) {
    case vigil_telemetry_EVENT_MODE_CHANGE:
      return format("%s -> %s", mode_name(e.from_mode), mode_name(e.mode));
    case vigil_telemetry_EVENT_INPUT_REJECTED:
      return e.detail < unsigned(hal::kRejectReasons) ? hal::to_string(hal::RejectReason(e.detail))
                                                      : format("reason %u", e.detail);
    case vigil_telemetry_EVENT_FALLBACK:
      return format("%u in a row", e.detail);
    case vigil_telemetry_EVENT_OVERRUN:
      return format("solve %.2f ms", e.detail * 1e-3);
    case vigil_telemetry_EVENT_SLIP:
      return format("%u cycles missed", e.detail);
    case vigil_telemetry_EVENT_INFEASIBLE_PLAN:
      return "executed, flagged";
    case vigil_telemetry_EVENT_PLAN_REFUSED:
      return e.detail < unsigned(hal::kPlanRefusals) ? hal::to_string(hal::PlanRefusal(e.detail))
                                                     : format("reason %u", e.detail);
  }
  return format("%u", e.detail);
}

std::uint32_t MonitorState::on_status(const vigil_telemetry_PlannerStatus& s,
                                      Clock::time_point rx) {
  const std::uint64_t restarts = status_seq_.restarts;
  const std::uint32_t missing = status_seq_.see(s.seq);
  if (missing > 0) last_gap_ = format("%u status samples lost before seq %u", missing, s.seq);
  // A new run's loop clock starts again: a rate over both runs is nonsense.
  if (status_seq_.restarts != restarts) recent_.clear();
  last_ = s;
  last_rx_ = rx;
  // A cycle without a solve repeats the last solve's fields: count each solve once.
  if (s.solved) {
    if (s.solve_stop < stops_.size()) ++stops_[s.solve_stop];
    // Before the first deadline-bound solve, a solve is INIT's start-up one.
    if (s.counters.solves == 0)
      startup_solve_ms_ = s.solve_us * 1e-3;
    else
      solve_us_.add(s.solve_us);
  }
  recent_.emplace_back(s.time_us, rx);
  if (recent_.size() > kRecent) recent_.pop_front();
  return missing;
}

std::uint32_t MonitorState::on_event(const vigil_telemetry_Event& e) {
  const std::uint32_t missing = event_seq_.see(e.seq);
  if (missing > 0) last_gap_ = format("%u events lost before event seq %u", missing, e.seq);
  events_.push_back(e);
  if (events_.size() > kEvents) events_.pop_front();
  return missing;
}

void MonitorState::on_plan(const vigil_telemetry_PlannedTrajectory& p) { plan_seq_.see(p.seq); }
void MonitorState::on_states(const vigil_telemetry_VehicleState& v) { states_seq_.see(v.seq); }

std::string MonitorState::snapshot(int domain, int publishers, Clock::time_point now) const {
  std::string out = format("vigil-monitor  domain %s  publishers %d\n",
                           domain < 0 ? "default" : std::to_string(domain).c_str(), publishers);
  if (!has_status()) return out + "waiting for status samples...\n";
  const vigil_telemetry_PlannerStatus& s = last_;
  const vigil_telemetry_LoopCounters& c = s.counters;
  double loop_hz = 0, rx_hz = 0;
  if (recent_.size() >= 2) {
    const double dt_loop = double(recent_.back().first - recent_.front().first) * 1e-6;
    const double dt_rx =
        std::chrono::duration<double>(recent_.back().second - recent_.front().second).count();
    const double n = double(recent_.size() - 1);
    loop_hz = dt_loop > 0 ? n / dt_loop : 0;
    rx_hz = dt_rx > 0 ? n / dt_rx : 0;
  }
  const double age_s = std::chrono::duration<double>(now - last_rx_).count();
  out += format("mode        %-10s seq %u  t %.1f s  cycles %u\n", mode_name(s.mode), s.seq,
                double(s.time_us) * 1e-6, c.cycles);
  if (age_s > kStaleAfterS)
    out += format("STALE       no status for %.1f s: every value below is from then\n", age_s);
  out += format("cycle rate  %.1f Hz (loop clock)  %.1f Hz received\n", loop_hz, rx_hz);
  out += format("solve       p50 %.2f ms  p99 %.2f ms  max %.2f ms  (%llu solves)  last %.2f ms",
                solve_percentile_ms(0.5), solve_percentile_ms(0.99), solve_percentile_ms(1.0),
                (unsigned long long)solves(), s.solve_us * 1e-3);
  out += startup_solve_ms_ < 0 ? std::string("\n")
                               : format("  start-up %.2f ms (no deadline)\n", startup_solve_ms_);
  // What ended the solve, where the status alone does not say it.
  const std::string status = hal::to_string(hal::SolveCode(s.solve_status));
  const std::string stop = hal::to_string(hal::StopCode(s.solve_stop));
  const std::string outcome = stop == status ? status : status + " (stop: " + stop + ")";
  // The solver says +inf when its solve returned no plan (diverged,
  // invalid input): no number to show, and the costs are not a plan's.
  const std::string violation = std::isfinite(s.max_violation)
                                    ? format("max violation %.3g", s.max_violation)
                                    : std::string("no plan returned");
  out += format("plan        %s%s, %u iterations, %s, min separation %.2f m%s\n",
                s.solved ? "" : "no solve this cycle; the last: ", outcome.c_str(),
                unsigned(s.iterations), violation.c_str(), s.min_separation_m,
                s.plan_fresh ? "" : " (not fresh)");
  out += format(
      "deadlines   overruns %u  slips %u  fallbacks %u  infeasible %u  rejected %u  late ticks "
      "%u\n",
      c.overruns, c.slips, c.fallbacks, c.infeasible_plans, c.rejected_inputs, c.command_late);
  // Why solved plans were not executed (each such cycle also falls back).
  const auto* r = c.refused_by_reason;
  out += format("refused     body %u  benign %u  conduct %u  worse than fallback %u  no plan %u\n",
                r[int(hal::PlanRefusal::body_clearance)],
                r[int(hal::PlanRefusal::benign_clearance)], r[int(hal::PlanRefusal::conduct)],
                r[int(hal::PlanRefusal::worse_than_fallback)], r[int(hal::PlanRefusal::no_plan)]);
  // Drops: refused by the publisher's ring; lost: taken, then not written.
  out += format("telemetry   drops %u  lost behind the link %u  link-down cycles %u\n",
                c.telemetry_drops, c.telemetry_lost, c.telemetry_down_cycles);
  out += format(
      "received    status %llu (lost %llu in %llu gaps)  events %llu (lost %llu)  plans %llu  "
      "states %llu\n",
      (unsigned long long)status_seq_.received, (unsigned long long)status_seq_.lost,
      (unsigned long long)status_seq_.gaps, (unsigned long long)event_seq_.received,
      (unsigned long long)event_seq_.lost, (unsigned long long)plan_seq_.received,
      (unsigned long long)states_seq_.received);
  if (!last_gap_.empty()) out += "GAP         " + last_gap_ + "\n";
  out += "last events\n";
  for (auto it = events_.rbegin(); it != events_.rend(); ++it)
    out += format("  %8.2f s  %-15s %s\n", double(it->time_us) * 1e-6, event_name(it->code),
                  event_detail(*it).c_str());
  return out;
}

std::string MonitorState::summary() const {
  std::string stops;
  for (std::size_t r = 0; r < stops_.size(); ++r)
    if (stops_[r] > 0)
      stops += format("%s%s %llu", stops.empty() ? "" : ", ", hal::to_string(hal::StopCode(r)),
                      (unsigned long long)stops_[r]);
  return format(
      "vigil-monitor: status %llu received (seq %u..%u), %llu lost in %llu gaps, %llu restarts; "
      "events %llu received, %llu lost; plans %llu; states %llu; solves by stop: %s",
      (unsigned long long)status_seq_.received, status_seq_.first, status_seq_.last,
      (unsigned long long)status_seq_.lost, (unsigned long long)status_seq_.gaps,
      (unsigned long long)status_seq_.restarts, (unsigned long long)event_seq_.received,
      (unsigned long long)event_seq_.lost, (unsigned long long)plan_seq_.received,
      (unsigned long long)states_seq_.received, stops.empty() ? "none received" : stops.c_str());
}

}  // namespace vigil::monitor
