#pragma once
// What vigil-monitor knows about the run it watches: the newest samples,
// sequence accounting per topic, solve-time statistics, the last events.
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <string>

#include "hal/dds/monitor/seq_tracker.hpp"
#include "hal/dds/monitor/solve_histogram.hpp"
#include "hal/solve_codes.hpp"
#include "vigil_telemetry.h"

namespace vigil::monitor {

using Clock = std::chrono::steady_clock;

// A view whose newest status is older than this says STALE: statuses come
// at 10 Hz (100 Hz in the benchmark), so a second without one is a run
// that ended, hung or lost its link, whatever its last mode said.
inline constexpr double kStaleAfterS = 1.0;

class MonitorState {
 public:
  // Each returns the samples missing before this one (a gap), 0 if none.
  std::uint32_t on_status(const vigil_telemetry_PlannerStatus& s, Clock::time_point rx);
  std::uint32_t on_event(const vigil_telemetry_Event& e);
  void on_plan(const vigil_telemetry_PlannedTrajectory& p);
  void on_states(const vigil_telemetry_VehicleState& v);

  bool has_status() const { return status_seq_.received > 0; }
  // The terminal view at `now`: a block of lines, newest values, and how
  // old the newest status is.
  std::string snapshot(int domain, int publishers, Clock::time_point now) const;
  // One line for scripts, printed at exit.
  std::string summary() const;

  const SeqTracker& status_seq() const { return status_seq_; }
  const SeqTracker& event_seq() const { return event_seq_; }
  // The deadline-bound solves' times (solve_histogram.hpp: to within 0.8 %).
  std::uint64_t solves() const { return solve_us_.count(); }
  double solve_percentile_ms(double p) const { return solve_us_.percentile_us(p) * 1e-3; }
  // Memory held for them: fixed, however long the run (no heap).
  std::size_t solve_time_bytes() const { return sizeof solve_us_; }

 private:
  vigil_telemetry_PlannerStatus last_{};
  SeqTracker status_seq_, event_seq_, plan_seq_, states_seq_;
  Clock::time_point last_rx_{};
  // Every deadline-bound solve received: the run's percentiles. INIT's
  // start-up solve runs on its iteration budget with no deadline (the
  // loop's solve counters leave it out too), so it is shown apart.
  SolveHistogram solve_us_;
  double startup_solve_ms_ = -1;  // < 0: not received
  // Loop time and arrival of the newest statuses of the current publisher
  // run (a restarted run's clock starts again).
  std::deque<std::pair<std::uint64_t, Clock::time_point>> recent_;
  std::deque<vigil_telemetry_Event> events_;                        // newest last
  std::string last_gap_;
  // Statuses received by what ended their solve (hal::StopCode).
  std::array<std::uint64_t, hal::kStopCodes> stops_{};
};

const char* mode_name(int mode);
const char* event_name(int code);
// The event's detail in words (a mode, a reject reason) or its number.
std::string event_detail(const vigil_telemetry_Event& e);

}  // namespace vigil::monitor
