#pragma once
// The closed-loop oncoming run every firmware target performs: the planner
// loop against the built-in kinematic plant, a summary line per second and
// a result line that tests compare across targets. Place in static storage.
#include "firmware/planner_loop.hpp"
#include "firmware/plant/kinematic_plant.hpp"
#include "firmware/text_line.hpp"
#include "hal/console.hpp"
#include "planner/scenarios/oncoming.hpp"

namespace vigil::firmware {

struct RunOptions {
  int cycles = 150;  // 15 s at the default 100 ms period
  double t_adv_s = 0.0;
  int summary_every = 10;
};

template <typename Scalar, int K = 150>
class OncomingRun {
 public:
  using Spec = planner::scenario::OncomingSpec<Scalar, K>;

  // Exit code: 0 when the run ended ACTIVE (or DEGRADED) without a
  // collision, 1 otherwise, 2 when the loop refused its configuration.
  int run(hal::Clock& clock, hal::Watchdog& watchdog, hal::TelemetrySink& telemetry,
          hal::Console& console, const RunOptions& opt, const LoopConfig& cfg = {}) {
    const Spec spec = planner::scenario::oncoming<Scalar, K>(
        planner::steps_before(Scalar(opt.t_adv_s), Scalar(0.1)));
    plant_.reset(spec, clock);
    const Hal hal{clock, plant_, plant_, telemetry, watchdog};
    if (loop_.init(hal, spec, cfg) != PlannerLoop<Spec>::InitError::none) {
      TextLine line;
      console.write(line.str("error: loop configuration rejected: ")
                        .str(to_string(loop_.config_error()))
                        .str("\n")
                        .c_str());
      return 2;
    }
    for (int c = 0; c < opt.cycles; ++c) {
      loop_.run_cycle();
      if (opt.summary_every > 0 && (c + 1) % opt.summary_every == 0) summary(console, c + 1);
    }
    return result(console);
  }

  const PlannerLoop<Spec>& loop() const { return loop_; }
  const KinematicPlant<Spec>& plant() const { return plant_; }

 private:
  void summary(hal::Console& console, int cycle) {
    const hal::LoopCounters& c = loop_.counters();
    const auto& x = plant_.state();
    TextLine line;
    line.str("t=").fixed(cycle * 0.1, 1).str("s mode=").str(to_string(loop_.mode()));
    line.str(" ego=(").fixed(double(x(0)), 2).str(",").fixed(double(x(1)), 2).str(") v=");
    line.fixed(double(x(3)), 2).str(" sep_min=").fixed(plant_.min_separation_m(), 2);
    // In SAFE_STOP or on a rejected input the cycle does not solve: the
    // status is then an earlier cycle's, and the line says so.
    line.str(loop_.solved_this_cycle() ? "m status=" : "m last_status=");
    line.str(planner::to_string(loop_.last_status()));
    line.str(" it=").integer(loop_.last_stats().iterations);
    line.str(" solve_ms=").fixed(c.solve_us_max * 1e-3, 2).str("max/");
    line.fixed(mean_solve_us(c) * 1e-3, 2).str("mean overruns=").integer(c.overruns);
    line.str(" fallbacks=").integer(c.fallbacks).str(" rejected=").integer(c.rejected_inputs);
    console.write(line.str("\n").c_str());
  }

  int result(hal::Console& console) {
    const hal::LoopCounters& c = loop_.counters();
    const auto& x = plant_.state();
    TextLine line;
    line.str("result mode=").str(to_string(loop_.mode()));
    line.str(" min_separation_m=").fixed(plant_.min_separation_m(), 4);
    line.str(" ego_x=").fixed(double(x(0)), 4).str(" ego_y=").fixed(double(x(1)), 4);
    line.str(" ego_v=").fixed(double(x(3)), 4).str(" cycles=").integer(c.cycles);
    line.str(" solves=").integer(c.solves).str(" overruns=").integer(c.overruns);
    line.str(" slips=").integer(c.slips).str(" fallbacks=").integer(c.fallbacks);
    line.str(" rejected=")
        .integer(c.rejected_inputs)
        .str(" infeasible=")
        .integer(c.infeasible_plans);
    line.str(" command_late=").integer(c.command_late);
    line.str(" command_late_us_max=").integer(c.command_late_us_max);
    line.str(" solve_us_max=").integer(c.solve_us_max);
    console.write(line.str("\n").c_str());
    const bool in_control =
        loop_.mode() == hal::Mode::active || loop_.mode() == hal::Mode::degraded;
    return in_control && plant_.min_separation_m() > 0.5 ? 0 : 1;
  }

  PlannerLoop<Spec> loop_;
  KinematicPlant<Spec> plant_;
};

}  // namespace vigil::firmware
