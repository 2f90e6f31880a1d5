// vigil-telemetry-bench: the planner loop at 100 Hz on the real clock
// (oncoming, K = 150 steps of 10 ms) for a given time, publishing a status
// every cycle, with telemetry off or into the DDS link. Prints the loop's
// cycle times: cycle start to its status handed over, which is the work a
// real-time target must fit in its period. toolchain/run-telemetry-bench.sh
// runs it both ways with vigil-monitor subscribed and reports the ratio.
// Never in ctest: it takes minutes of real time.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "firmware/planner_loop.hpp"
#include "firmware/plant/kinematic_plant.hpp"
#include "hal/dds/telemetry_link.hpp"
#include "hal/posix/posix_clock.hpp"
#include "hal/posix/realtime.hpp"
#include "hal/software_watchdog.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/oncoming.hpp"

namespace {

using Spec = vigil::planner::scenario::OncomingSpec<double, 150>;
vigil::firmware::PlannerLoop<Spec> g_loop;
vigil::firmware::KinematicPlant<Spec> g_plant;

// Measures each cycle when its status frame has been handed to the sink
// behind it (the hand-over included), into storage reserved up front.
class TimedSink final : public vigil::hal::TelemetrySink {
 public:
  TimedSink(vigil::hal::TelemetrySink& inner, const vigil::hal::Clock& clock, std::size_t cycles)
      : inner_(inner), clock_(clock) {
    cycle_us_.reserve(cycles + 16);
  }
  bool publish(const vigil::hal::StatusFrame& f) override {
    const bool ok = inner_.publish(f);
    if (cycle_us_.size() < cycle_us_.capacity())
      cycle_us_.push_back(double(clock_.now_us() - f.time_us));
    return ok;
  }
  bool publish(const vigil::hal::EventFrame& f) override { return inner_.publish(f); }
  bool publish(const vigil::hal::TrajectoryFrame& f) override { return inner_.publish(f); }
  bool publish(const vigil::hal::StatesFrame& f) override { return inner_.publish(f); }
  bool link_up() const override { return inner_.link_up(); }
  std::vector<double>& cycle_us() { return cycle_us_; }

 private:
  vigil::hal::TelemetrySink& inner_;
  const vigil::hal::Clock& clock_;
  std::vector<double> cycle_us_;
};

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::size_t(p * double(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 60;
  bool telemetry = false;
  long domain = -1;
  int rt_priority = 0;
  bool encounter = false;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--telemetry") == 0) {
      telemetry = true;
    } else if (std::strcmp(argv[a], "--seconds") == 0 && a + 1 < argc) {
      seconds = std::atof(argv[++a]);
    } else if (std::strcmp(argv[a], "--encounter") == 0) {
      encounter = true;
    } else if (std::strcmp(argv[a], "--rt") == 0 && a + 1 < argc) {
      rt_priority = std::atoi(argv[++a]);
    } else if (std::strcmp(argv[a], "--domain") == 0 && a + 1 < argc) {
      domain = std::atol(argv[++a]);
    } else {
      const bool help = std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0;
      std::fprintf(help ? stdout : stderr,
                   "usage: vigil-telemetry-bench [--seconds S] [--rt PRIORITY] [--encounter] "
                   "[--telemetry [--domain N]]\n");
      return help ? 0 : 2;
    }
  }
  Spec spec = vigil::planner::scenario::oncoming<double, 150>(0);
  spec.dt_s = 0.01;  // one planner step per 10 ms cycle: 100 Hz replanning and status
  // The other car 1 km ahead: the same warm re-solve every cycle in both
  // runs, so the ratio measures telemetry, not where the encounter left
  // the loop (an encounter can end one run in SAFE_STOP, where cycles stop
  // solving, and not the other). --encounter keeps the 30 m start.
  if (!encounter) spec.x0(7) = 1000.0;
  vigil::firmware::LoopConfig cfg;
  cfg.replan_period_us = 10000;
  cfg.command_period_us = 1000;
  cfg.solve_budget_us = 8000;
  const int cycles = int(seconds * 100);

  vigil::hal::posix::PosixClock clock;
  vigil::hal::SoftwareWatchdog watchdog(clock, 2 * cfg.replan_period_us);
  vigil::hal::dds::TelemetryLink link;
  if (telemetry && !link.open("vigil-telemetry-bench", domain)) return 2;
  // After the link is open: DDS's threads and the writer keep the normal
  // policy, only this (the loop's) thread becomes real-time.
  if (rt_priority > 0) {
    const std::string why = vigil::hal::posix::make_calling_thread_realtime(rt_priority);
    if (!why.empty()) {
      std::fprintf(stderr, "vigil-telemetry-bench: --rt %d: %s\n", rt_priority, why.c_str());
      return 2;
    }
  }
  TimedSink timed(link.sink(), clock, std::size_t(cycles));
  g_plant.reset(spec, clock);
  const vigil::firmware::Hal hal{clock, g_plant, g_plant, timed, watchdog};
  if (g_loop.init(hal, spec, cfg) != vigil::firmware::PlannerLoop<Spec>::InitError::none) {
    std::fprintf(stderr, "vigil-telemetry-bench: loop refused its configuration: %s\n",
                 vigil::firmware::to_string(g_loop.config_error()));
    return 2;
  }
  g_loop.run_cycle();  // INIT's cold solve, not a real-time cycle
  timed.cycle_us().clear();
  for (int c = 0; c < cycles; ++c) g_loop.run_cycle();
  link.close(g_loop.counters());
  const vigil::hal::LoopCounters& k = g_loop.counters();
  const std::vector<double>& us = timed.cycle_us();
  std::printf(
      "telemetry=%s cycles=%zu mode=%s cycle_us_p50=%.0f cycle_us_p99=%.0f cycle_us_max=%.0f "
      "overruns=%u slips=%u telemetry_drops=%u telemetry_down_cycles=%u rt_priority=%d\n",
      telemetry ? "on" : "off", us.size(), vigil::hal::to_string(g_loop.mode()),
      percentile(us, 0.5), percentile(us, 0.99), percentile(us, 1.0), k.overruns, k.slips,
      k.telemetry_drops, k.telemetry_down_cycles, rt_priority);
  return 0;
}
