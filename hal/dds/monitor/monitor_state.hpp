#pragma once
// What vigil-monitor knows about the run it watches: the newest samples,
// sequence accounting per topic, solve-time statistics, the last events.
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "hal/dds/monitor/seq_tracker.hpp"
#include "planner/core/status.hpp"
#include "vigil_telemetry.h"

namespace vigil::monitor {

using Clock = std::chrono::steady_clock;

class MonitorState {
 public:
  // Each returns the samples missing before this one (a gap), 0 if none.
  std::uint32_t on_status(const vigil_telemetry_PlannerStatus& s, Clock::time_point rx);
  std::uint32_t on_event(const vigil_telemetry_Event& e);
  void on_plan(const vigil_telemetry_PlannedTrajectory& p);
  void on_states(const vigil_telemetry_VehicleState& v);

  bool has_status() const { return status_seq_.received > 0; }
  // The terminal view: a block of lines, newest values.
  std::string snapshot(int domain, int publishers) const;
  // One line for scripts, printed at exit.
  std::string summary() const;

  const SeqTracker& status_seq() const { return status_seq_; }
  const SeqTracker& event_seq() const { return event_seq_; }

 private:
  vigil_telemetry_PlannerStatus last_{};
  SeqTracker status_seq_, event_seq_, plan_seq_, states_seq_;
  std::vector<double> solve_ms_;  // every solved status received: the run's percentiles
  std::deque<std::pair<std::uint64_t, Clock::time_point>> recent_;  // loop time, arrival
  std::deque<vigil_telemetry_Event> events_;                        // newest last
  std::string last_gap_;
  // Statuses received by what ended their solve (planner::StopReason).
  std::array<std::uint64_t, planner::kStopReasons> stops_{};
};

const char* mode_name(int mode);
const char* event_name(int code);
// The event's detail in words (a mode, a reject reason) or its number.
std::string event_detail(const vigil_telemetry_Event& e);

}  // namespace vigil::monitor
