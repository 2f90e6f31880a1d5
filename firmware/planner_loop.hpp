#pragma once
// The cyclic executive (architecture.md): every replan period it reads,
// validates, solves under a deadline, and reports; every command period it
// applies the executed strategy u_k - P_k (x - x_k). All memory is inside
// this object, which targets place in static storage.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>

#include "firmware/active_plan.hpp"
#include "firmware/benign_clearance.hpp"
#include "firmware/body_clearance.hpp"
#include "firmware/input_validation.hpp"
#include "firmware/loop_config.hpp"
#include "firmware/mode_machine.hpp"
#include "firmware/perf_counters.hpp"
#include "firmware/plan_frame.hpp"
#include "firmware/safe_stop.hpp"
#include "firmware/solve_codes.hpp"
#include "hal/actuator.hpp"
#include "hal/clock.hpp"
#include "hal/telemetry.hpp"
#include "hal/vehicle_state.hpp"
#include "hal/watchdog.hpp"
#include "planner/control/benign_prediction.hpp"
#include "planner/scenarios/game_settings.hpp"
#include "planner/solver/constraint_state.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"

namespace vigil::firmware {

struct Hal {
  hal::Clock& clock;
  hal::VehicleStateSource& states;
  hal::ActuatorSink& actuator;
  hal::TelemetrySink& telemetry;
  hal::Watchdog& watchdog;
  // Times the solves when given. A lockstep simulator's clock stands still
  // while the loop computes; SIL passes a real clock here to report how
  // long the solves took. Deadlines always follow `clock`.
  const hal::Clock* stopwatch = nullptr;
};

template <typename Spec>
class PlannerLoop {
 public:
  using P = typename Spec::P;
  using Scalar = typename P::Scalar;
  using Solver = planner::IlqSolver<Spec>;
  static constexpr int K = P::K;
  static constexpr double kMaxTickGap_s = 0.1;  // what a tick carries the last command over
  static_assert(P::template Model<0>::kStates == 6, "the ego is a bicycle6 car");

  enum class InitError : std::uint8_t { none, config, spec };

  // INIT: takes the game and the configuration. Nothing is allocated here
  // or later; the object itself is the memory.
  InitError init(const Hal& hal, const Spec& spec, const LoopConfig& cfg) {
    reset_state();
    hal_ = &hal;
    cfg_ = cfg;
    spec_ = spec;
    config_error_ = check(cfg, double(spec.dt_s));
    if (config_error_ != ConfigError::none) return InitError::config;
    if (planner::validate(spec) != planner::InputError::none) return InitError::spec;
    for (int r = 0; r < spec.num_rows; ++r)
      if (spec.rows[r].kind == planner::RowKind::lane && spec.rows[r].owner == 0 &&
          !(cfg.safe_stop_offset_m < double(spec.rows[r].bound))) {
        config_error_ = ConfigError::stop_offset_outside_lane;
        return InitError::config;
      }
    step_us_ = hal::Micros(double(spec.dt_s) * 1e6 + 0.5);
    opt_ = planner::scenario::solver_options<Spec>();
    opt_.max_iterations = cfg.max_iterations;
    modes_ = ModeMachine(cfg.max_fallback_cycles);
    const hal::Micros t = hal.clock.now_us();
    next_cycle_us_ = t;
    next_tick_us_ = t;
    ready_to_run_ = true;
    return InitError::none;
  }

  // One replan cycle and the command ticks up to the next one.
  void run_cycle() {
    if (!ready_to_run_) return;
    hal::Clock& clock = hal_->clock;
    hal::Micros t_c = next_cycle_us_;
    clock.sleep_until_us(t_c);
    const hal::Micros start = clock.now_us();
    if (start >= t_c + cfg_.replan_period_us) {  // whole cycles were missed
      const hal::Micros missed = (start - t_c) / cfg_.replan_period_us;
      counters_.slips += std::uint32_t(missed);
      t_c += missed * cfg_.replan_period_us;
      next_tick_us_ = t_c;
      event(hal::EventCode::slip, std::uint32_t(missed), t_c);
    }
    if (counters_.cycles > 0 && !after_resync_)
      record_interval(counters_, start - last_start_us_, cfg_.replan_period_us);
    after_resync_ = false;
    last_start_us_ = start;
    ++counters_.cycles;
    release_us_ = t_c + cfg_.solve_budget_us;

    serve_ticks(t_c, false);  // the tick at t_c, with the plan being executed
    solved_ = false;
    const CycleOutcome outcome = replan(t_c);
    const hal::Mode before = modes_.mode();
    const hal::Mode after = modes_.step(outcome);
    if (after != before) mode_changed(before, after, t_c);
    if (outcome == CycleOutcome::no_plan && after != hal::Mode::safe_stop && plan_.valid) {
      ++counters_.fallbacks;
      event(hal::EventCode::fallback, std::uint32_t(modes_.consecutive_fallbacks()), t_c);
    }
    publish_status(t_c);
    publish_plan(t_c);
    hal_->watchdog.kick();
    next_cycle_us_ = t_c + cfg_.replan_period_us;
    if (resync_) {  // INIT's solve took as long as it took: start the cycle grid now
      resync_ = false;
      after_resync_ = true;  // the interval to the next start is not a period
      next_cycle_us_ = next_tick_us_ = clock.now_us();
      return;
    }
    serve_ticks(next_cycle_us_ - 1, true);
  }

  hal::Mode mode() const { return modes_.mode(); }
  const hal::LoopCounters& counters() const { return counters_; }
  const typename Solver::Stats& last_stats() const { return ws_.stats; }
  const ActivePlan<Spec>& plan() const { return plan_; }
  ConfigError config_error() const { return config_error_; }
  const Spec& spec() const { return spec_; }
  Scalar min_separation_m() const { return min_separation_m_; }
  planner::SolveStatus last_status() const { return last_status_; }
  std::uint32_t last_solve_us() const { return last_solve_us_; }
  // Whether the last cycle called the solver. SAFE_STOP and a rejected input
  // do not, and then last_stats(), last_status() and last_solve_us() still
  // describe an earlier cycle's solve.
  bool solved_this_cycle() const { return solved_; }

 private:
  // The solver polls expired() between iterations and calls service()
  // every few steps inside them, so command ticks due during a solve wait
  // for at most a few steps of it (not a whole iteration, ~10 ms on the M7).
  // Ticks at or after the release time wait for the plan being staged, so
  // the solve must be done by then: expired() says so once two stretches of
  // work, each as long as the longest between two polls of this solve (the
  // first counted from the solve's start), would run past the release: the
  // next one, and the solve's closing passes with the loop's checks of its
  // plan. One stretch was not enough: a later one can be longer than any
  // before it (a damping increase sweeps again), and under qemu-aarch64 the
  // fake-clock test's solve then ended 40 us past its budget. Polled against
  // the release itself, a solve overran it by up to one iteration and its
  // closing passes (0.1-0.6 ms on the host, an iteration is ~13 ms on the
  // M7), and the ticks after it waited.
  struct Deadline {
    PlannerLoop* loop;
    mutable hal::Micros last_poll_us;
    mutable hal::Micros longest_gap_us = 0;

    Deadline(PlannerLoop* l, hal::Micros start_us) : loop(l), last_poll_us(start_us) {}
    void service() const { loop->serve_ticks_due(); }
    bool expired() const {
      service();
      const hal::Micros now = loop->hal_->clock.now_us();
      longest_gap_us = std::max(longest_gap_us, now - last_poll_us);
      last_poll_us = now;
      return now + 2 * longest_gap_us >= loop->release_us_;
    }
  };

  // The command ticks that fall inside the loop's own rollouts (the
  // fallback's, the clearance check's) are served from them as from a
  // solve's: on the M7 a 150-step rollout is about 1 ms.
  planner::ServiceHook tick_service() {
    return {[](void* self) { static_cast<PlannerLoop*>(self)->serve_ticks_due(); }, this};
  }

  // From inside a solve or a rollout: the ticks due by now, but none at or
  // after the release, which wait for the plan being staged.
  void serve_ticks_due() {
    const hal::Micros now = hal_->clock.now_us();
    serve_ticks(now < release_us_ ? now : release_us_ - 1, false);
  }

  // Everything a previous run left behind; the workspace is refilled by
  // INIT's solve.
  void reset_state() {
    plan_.valid = false;
    ws_.has_solution = false;
    counters_ = hal::LoopCounters{};
    staged_ = staged_infeasible_ = ready_to_run_ = false;
    ws_holds_guess_ = ws_guess_is_plan_ = resync_ = after_resync_ = cold_next_ = false;
    last_status_ = planner::SolveStatus::invalid_input;
    last_solve_us_ = status_seq_ = event_seq_ = plan_seq_ = states_seq_ = 0;
    last_separation_m_ = Scalar(0);
    min_separation_m_ = Scalar(1e30);
    for (double& v : last_ego_) v = 0;
    stopping_ = stop_side_chosen_ = commanded_ = stop_v_known_ = false;
    stop_lateral_m_ = stop_offset_m_s2_ = stop_v_before_m_s_ = 0.0;
  }

  // The actuators' limits: a plan asking for more is clipped and counted.
  double saturate(double v, double limit) {
    if (v > limit || v < -limit) {
      ++counters_.commands_saturated;
      return v > 0 ? limit : -limit;
    }
    return v;
  }

  const hal::Clock& stopwatch() const { return hal_->stopwatch ? *hal_->stopwatch : hal_->clock; }

  // SAFE_STOP solves nothing, but still reads, checks and reports what
  // it measures: the states frames, the separation and the rejects go on.
  CycleOutcome replan(hal::Micros t_c) {
    hal::VehicleStates in;
    typename P::State x0;
    Measured measured;
    std::optional<hal::RejectReason> why;
    if (!hal_->states.read(in)) {
      why = hal::RejectReason::read_failed;
    } else {
      publish_states(in, t_c);
      why = to_game_state<P>(in, hal_->clock.now_us(), cfg_, x0, measured);
    }
    if (why) {
      record_reject(counters_, *why);
      event(hal::EventCode::input_rejected, std::uint32_t(*why), t_c);
      return exhausted(t_c) ? CycleOutcome::plan_exhausted : CycleOutcome::no_plan;
    }
    update_separation(x0);
    if (modes_.mode() == hal::Mode::safe_stop) return CycleOutcome::no_plan;
    for (int s = 0; s < 6; ++s) last_ego_[s] = double(x0(s));
    spec_.x0 = x0;
    if (modes_.mode() == hal::Mode::init) return bootstrap(t_c);

    // The workspace holds the last usable solve (or INIT's guess); after an
    // unusable one it is refilled from the executed plan. A plan moves on by
    // the whole steps since its x_0; the guess has no time of its own.
    staged_ = false;
    bool warm = ws_holds_guess_;
    if (plan_.valid && (!ws_holds_guess_ || ws_guess_is_plan_)) {
      if (!ws_holds_guess_) plan_.restore(ws_);
      const long long s = plan_.steps_at(measured.stamp_us, step_us_);
      planner::shift_solution(spec_, ws_, s < 0 ? 0 : int(s));
      warm = true;
    }
    const Scalar fallback_violation = plan_.valid ? fallback_violation_from(x0) : Scalar(0);
    // A warm start carries the last solve's multipliers and stiff penalties;
    // after a measured state has pulled the game away from the plan they can
    // trap the next solve (issue 2's notes). An unusable warm solve makes the
    // next cycle start cold.
    if (cold_next_) {
      warm = false;
      ++counters_.cold_restarts;
    }
    const hal::Micros t0 = stopwatch().now_us();
    Deadline deadline{this, hal_->clock.now_us()};
    const auto& st = warm ? Solver::resolve(spec_, ws_, opt_, deadline)
                          : Solver::solve(spec_, ws_, opt_, deadline);
    const hal::Micros solve_us = stopwatch().now_us() - t0;
    solved_ = true;
    if (st.warm_dropped) ++counters_.cold_restarts;  // the solver found the warm start unusable
    record_solve(counters_, solve_us);
    last_solve_us_ = clamp_us(solve_us);
    last_status_ = st.status;
    if (st.status == planner::SolveStatus::deadline) {
      ++counters_.overruns;
      event(hal::EventCode::overrun, clamp_us(solve_us), t_c);
    }
    const auto refused = refusal(st, plan_.valid, fallback_violation);
    if (refused) {
      ++counters_.refused_by_reason[int(*refused)];
      event(hal::EventCode::plan_refused, std::uint32_t(*refused), t_c);
    }
    const bool fresh = !refused;
    cold_next_ = warm && !fresh;
    if (!fresh) {
      ws_holds_guess_ = false;
      return exhausted(t_c) ? CycleOutcome::plan_exhausted : CycleOutcome::no_plan;
    }
    ws_holds_guess_ = true;
    ws_guess_is_plan_ = true;
    staged_ = true;
    staged_t0_us_ = measured.stamp_us;
    staged_infeasible_ = st.status == planner::SolveStatus::infeasible;
    if (staged_infeasible_) {
      ++counters_.infeasible_plans;
      event(hal::EventCode::infeasible_plan, 0, t_c);
    }
    return CycleOutcome::fresh_plan;
  }

  // INIT: one cold solve with the iteration budget only (start-up, nothing
  // is executed yet). Its result only seeds the first warm start; the world
  // is not under the planner's control until READY's first released plan.
  // A guess that is not usable seeds nothing, and READY starts cold: INIT
  // must not wait for a good guess while the vehicle may already be moving.
  CycleOutcome bootstrap(hal::Micros t_c) {
    const hal::Micros t0 = stopwatch().now_us();
    const auto& st = Solver::solve(spec_, ws_, opt_);
    last_solve_us_ = clamp_us(stopwatch().now_us() - t0);
    solved_ = true;
    last_status_ = st.status;
    ws_holds_guess_ = !refusal(st, false, Scalar(0));
    ws_guess_is_plan_ = false;
    mode_changed(hal::Mode::init, modes_.initialised(), t_c);
    resync_ = true;
    return CycleOutcome::bootstrap;
  }

  // The max violation of the shifted previous strategy rolled out from the
  // new x_0: what the loop would execute without this cycle's solve.
  Scalar fallback_violation_from(const typename P::State& x0) {
    scratch_.x[0] = x0;
    const planner::ServiceHook service = tick_service();
    for (int k = 0; k < K; ++k) {
      service.at_step(k);
      scratch_.u[k] =
          ws_.solution.u[k] - ws_.gain[k].lazyProduct(scratch_.x[k] - ws_.solution.x[k]);
      planner::joint_step(spec_, scratch_.x[k], scratch_.u[k], scratch_.x[k + 1],
                          static_cast<planner::LinearModel<P>*>(nullptr));
    }
    using Rows = std::array<Scalar, Spec::kMaxRows>;
    return planner::max_violation(spec_, scratch_, 1, static_cast<Rows*>(nullptr)).max;
  }

  // The ego's lane, speed and steering rows are its own conduct. A plan
  // that breaks one of them by more than the tolerance beyond where the
  // measured state already is, within the steps the loop may execute it
  // before a newer plan or SAFE_STOP takes over, is not a motion the car can
  // drive (wheels past their stops, speed past the limit): the solver went
  // astray, whatever its status says. Proximity rows are what an infeasible
  // game gives up; the comparison with the executed plan judges those.
  bool conduct_is_sane() const {
    const long long per_cycle = cfg_.replan_period_us / step_us_;
    const int last = int(std::min<long long>(K, (cfg_.max_fallback_cycles + 1) * per_cycle));
    for (int r = 0; r < spec_.num_rows; ++r) {
      const auto& row = spec_.rows[r];
      if (row.owner != 0 || row.kind == planner::RowKind::proximity) continue;
      const Scalar allowed =
          std::max(Scalar(0), planner::constraint_value(spec_, row, spec_.x0).value) +
          Scalar(cfg_.conduct_tolerance);
      for (int k = 1; k <= last; ++k)
        if (planner::constraint_value(spec_, row, ws_.solution.x[k]).value > allowed) return false;
    }
    return true;
  }

  // The others' benign prediction into scratch_, over both checks' horizons.
  int clearance_steps() const { return int(cfg_.clearance_lookahead_us / step_us_); }
  int stopping_steps() const {
    const double steps = stopping_horizon_s(cfg_, double(spec_.x0(3))) * 1e6 / double(step_us_);
    return int(std::min(double(K), std::ceil(steps)));
  }
  void predict_benign_traffic() {
    planner::control::predict_benign(spec_,
                                     std::min(K, std::max(clearance_steps(), stopping_steps())),
                                     Scalar(0), scratch_, tick_service());
  }

  // How far a plan is outside its constraints. Slack is not a merit: a plan
  // that meets every row is as good as one that meets them with room.
  static Scalar excess(Scalar violation) { return violation > Scalar(0) ? violation : Scalar(0); }

  // Why a solved plan is not to be executed; nothing when it is.
  std::optional<hal::PlanRefusal> refusal(const typename Solver::Stats& st, bool warm,
                                          Scalar fallback_violation) {
    using S = planner::SolveStatus;
    using R = hal::PlanRefusal;
    if (!ws_.has_solution || !planner::strategy_is_finite(ws_.solution, ws_.gain))
      return R::no_plan;
    predict_benign_traffic();
    if (!bodies_stay_apart<P>(ws_.solution, scratch_, stopping_steps(), cfg_.bodies,
                              cfg_.body_margin_m))
      return R::body_clearance;
    // An unconverged plan also keeps the distance of the ego's proximity
    // rows from the prediction (firmware/benign_clearance.hpp).
    if (st.status != S::converged) {
      if (!conduct_is_sane()) return R::conduct;
      if (!keeps_clear_of_prediction(spec_, ws_.solution, scratch_, clearance_steps(),
                                     cfg_.conduct_tolerance))
        return R::benign_clearance;
    }
    switch (st.status) {
      case S::converged:
        return std::nullopt;
      case S::infeasible:
        // Flagged and executed, unless it violates the constraints clearly
        // more than the plan already being executed (a solver gone astray).
        if (!warm ||
            excess(st.max_violation) <= excess(fallback_violation) + cfg_.infeasible_margin)
          return std::nullopt;
        return R::worse_than_fallback;
      case S::max_iterations:
      case S::deadline:
        if (st.iterations < 1) return R::no_plan;
        if (!warm || excess(st.max_violation) <= excess(fallback_violation)) return std::nullopt;
        return R::worse_than_fallback;
      case S::diverged:
      case S::invalid_input:
        return R::no_plan;
    }
    return R::no_plan;
  }

  bool exhausted(hal::Micros t_c) const {
    return plan_.valid && plan_.steps_at(t_c, step_us_) >= K - 1;
  }

  // Command ticks with scheduled time <= up_to. Each is stamped with its
  // scheduled time, so what is applied does not depend on when it was served.
  void serve_ticks(hal::Micros up_to, bool sleep) {
    while (next_tick_us_ <= up_to) {
      if (sleep) hal_->clock.sleep_until_us(next_tick_us_);
      const hal::Micros t = next_tick_us_;
      const hal::Micros now = hal_->clock.now_us();
      if (staged_ && t >= release_us_) {
        plan_.take(ws_, staged_t0_us_, staged_infeasible_);
        staged_ = false;
      }
      if (command(t)) record_command(counters_, now > t ? now - t : 0, cfg_.command_period_us);
      next_tick_us_ += cfg_.command_period_us;
    }
  }

  // False when nothing was written (INIT: not in control yet).
  bool command(hal::Micros t) {
    if (modes_.mode() == hal::Mode::init) return false;
    hal::VehicleStates in;
    typename P::State z;
    Measured measured;
    const bool read = hal_->states.read(in);
    const bool have_state =
        read && !to_game_state<P>(in, hal_->clock.now_us(), cfg_, z, measured, t);
    if (!have_state) ++counters_.tick_inputs_rejected;
    // The stop needs only the ego: a fault on another road user does not
    // make it brake on dead reckoning.
    const bool have_ego =
        have_state || (read && modes_.mode() == hal::Mode::safe_stop &&
                       !to_game_state<P>(in, hal_->clock.now_us(), cfg_, z, measured, t, 1));
    if (have_ego)
      for (int s = 0; s < 6; ++s) last_ego_[s] = double(z(s));
    // Since the last command, as far as the loop can tell (after a slip,
    // more than a period; bounded so one long gap cannot run the ramps off).
    const double wheelbase_m = double(std::get<0>(spec_.models).wheelbase_m);
    const double gap_s =
        commanded_ ? std::min(double(t - last_command_.stamp_us) * 1e-6, kMaxTickGap_s) : 0.0;
    // Without a plan (READY before its first) the loop holds what the car
    // is doing: zero rates at the steering angle measured (or, without a
    // measurement, dead-reckoned on) and at the acceleration last commanded,
    // zero before any: a measured acceleration is a difference of speeds,
    // too noisy to hold (holding it, 5 of the 6 seed-1 intersection SIL
    // runs collided). A straight wheel would be a step for a car handed
    // over mid-bend.
    hal::Command c;
    if (!plan_.valid && modes_.mode() != hal::Mode::safe_stop) {
      if (!have_state) dead_reckon(last_ego_, last_ego_[4], last_ego_[5], gap_s, wheelbase_m);
      c.steer_rad = last_ego_[4];
      c.accel_m_s2 = commanded_ ? last_command_.accel_m_s2 : 0.0;
    }
    if (modes_.mode() != hal::Mode::safe_stop && plan_.valid) {
      typename P::State x_ref;
      if (reference_at(plan_, t, step_us_, x_ref)) {
        if (!have_state)
          for (int s = 0; s < 6; ++s) last_ego_[s] = double(x_ref(s));
        // Without a trusted measurement the plan's own state stands in: the
        // feedback term vanishes and the feed-forward is applied.
        const typename P::Control u =
            feedback_law(plan_, t, step_us_, have_state ? z : x_ref, x_ref);
        c.steer_rate_rad_s = saturate(double(u(0)), cfg_.max_steer_rate_rad_s);
        c.jerk_m_s3 = saturate(double(u(1)), cfg_.max_jerk_m_s3);
        c.steer_rad = double(x_ref(4));
        c.accel_m_s2 = double(x_ref(5));
      } else {
        const hal::Mode before = modes_.mode();
        modes_.force_safe_stop();
        mode_changed(before, hal::Mode::safe_stop, t);
      }
    }
    if (modes_.mode() == hal::Mode::safe_stop) {
      // The stop moves the steering angle and acceleration of its last
      // command on by that command's rates over the time since. It takes
      // over the steering angle measured (the knuckles report it directly)
      // and the acceleration last commanded: a measured acceleration is a
      // difference of speeds, too noisy to start a jerk-limited ramp from.
      // Without a trusted measurement it carries its own state on the same
      // way (dead_reckon).
      double steer_rad = last_ego_[4], accel_m_s2 = last_ego_[5];
      if (commanded_) {
        accel_m_s2 = last_command_.accel_m_s2 + last_command_.jerk_m_s3 * gap_s;
        if (stopping_) {
          steer_rad = last_command_.steer_rad + last_command_.steer_rate_rad_s * gap_s;
          if (!have_ego)
            dead_reckon(last_ego_, last_command_.steer_rad, last_command_.accel_m_s2, gap_s,
                        wheelbase_m);
        }
      }
      // Only a measured speed tells an offset; dead reckoning assumes none.
      if (stopping_ && have_ego && stop_v_known_)
        stop_offset_m_s2_ = estimate_accel_offset(
            stop_offset_m_s2_, last_ego_[3], stop_v_before_m_s_,
            last_command_.accel_m_s2 + 0.5 * last_command_.jerk_m_s3 * gap_s, gap_s);
      stop_v_known_ = have_ego;
      stop_v_before_m_s_ = last_ego_[3];
      stopping_ = true;
      if (!stop_side_chosen_ && have_state) {
        stop_lateral_m_ = stop_side(z);
        stop_side_chosen_ = true;
      }
      c = safe_stop_command(spec_.lanes[0], last_ego_, steer_rad, accel_m_s2, stop_lateral_m_,
                            cfg_.safe_stop_decel_m_s2, cfg_.safe_stop_jerk_m_s3, stop_offset_m_s2_);
    }
    c.stamp_us = t;
    hal_->actuator.write(c);
    last_command_ = c;
    commanded_ = true;
    return true;
  }

  // Chosen once, from the first trusted measurement in SAFE_STOP (until
  // then the car stops on the centre line), so it does not weave when the
  // nearest road user changes sides.
  double stop_side(const typename P::State& x) const {
    if (P::N < 2 || cfg_.safe_stop_offset_m == 0.0) return 0.0;
    Scalar d2;
    const int o = P::state_offset[nearest_other(x, d2)];
    return stop_lateral_target_m(spec_.lanes[0], last_ego_, double(x(o)), double(x(o + 1)),
                                 cfg_.safe_stop_offset_m);
  }

  // The other player nearest the ego and its squared distance (m^2; the
  // largest Scalar when there is none).
  static int nearest_other(const typename P::State& x, Scalar& d2) {
    int nearest = 1;
    d2 = std::numeric_limits<Scalar>::max();
    for (int i = 1; i < P::N; ++i) {
      const int o = P::state_offset[i];
      const Scalar d = (x.template segment<2>(o) - x.template segment<2>(0)).squaredNorm();
      if (d < d2) {
        d2 = d;
        nearest = i;
      }
    }
    return nearest;
  }

  void update_separation(const typename P::State& x) {
    Scalar d2;
    nearest_other(x, d2);
    const Scalar best = std::sqrt(d2);
    last_separation_m_ = best;
    if (best < min_separation_m_) min_separation_m_ = best;
  }

  void mode_changed(hal::Mode from, hal::Mode to, hal::Micros t) {
    ++counters_.mode_transitions;
    hal::EventFrame e;
    e.code = hal::EventCode::mode_change;
    e.from = from;
    e.mode = to;
    e.detail = std::uint32_t(to);
    send(e, t);
  }

  void event(hal::EventCode code, std::uint32_t detail, hal::Micros t) {
    hal::EventFrame e;
    e.code = code;
    e.from = modes_.mode();
    e.mode = modes_.mode();
    e.detail = detail;
    send(e, t);
  }

  void send(hal::EventFrame& e, hal::Micros t) {
    e.seq = event_seq_++;
    e.time_us = t;
    if (!hal_->telemetry.publish(e)) ++counters_.telemetry_drops;
  }

  void publish_status(hal::Micros t) {
    hal::StatusFrame f;
    f.seq = status_seq_++;
    f.time_us = t;
    f.mode = modes_.mode();
    f.solve_status = solve_code(last_status_);
    f.solve_stop = stop_code(ws_.stats.stop);
    f.solved = solved_;
    f.plan_fresh = staged_;
    f.solve_us = last_solve_us_;
    f.iterations = std::uint16_t(ws_.stats.iterations);
    f.max_violation = double(ws_.stats.max_violation);
    f.players = P::N;
    for (int i = 0; i < P::N; ++i) f.cost[i] = double(ws_.stats.cost[i]);
    f.min_separation_m = double(last_separation_m_);
    if (!hal_->telemetry.link_up()) ++counters_.telemetry_down_cycles;
    counters_.telemetry_lost =
        std::uint32_t(std::min<std::uint64_t>(hal_->telemetry.frames_lost(), 0xffffffffu));
    f.counters = counters_;
    if (!hal_->telemetry.publish(f)) ++counters_.telemetry_drops;
  }

  // This cycle's solve when it produced a plan, else the one executed;
  // nothing in SAFE_STOP, which executes no plan.
  void publish_plan(hal::Micros t) {
    const bool fresh = staged_;
    if (modes_.mode() == hal::Mode::safe_stop || (!fresh && !plan_.valid)) return;
    plan_frame_.seq = plan_seq_++;
    plan_frame_.time_us = t;
    plan_frame_.fresh = fresh;
    plan_frame_.plan_t0_us = fresh ? staged_t0_us_ : plan_.t0_us;
    fill_plan_frame(spec_, fresh ? ws_.solution : plan_.traj, step_us_, plan_frame_);
    if (!hal_->telemetry.publish(plan_frame_)) ++counters_.telemetry_drops;
  }

  void publish_states(const hal::VehicleStates& in, hal::Micros t) {
    states_frame_.seq = states_seq_++;
    states_frame_.time_us = t;
    states_frame_.states = in;
    if (!hal_->telemetry.publish(states_frame_)) ++counters_.telemetry_drops;
  }

  const Hal* hal_ = nullptr;
  LoopConfig cfg_{};
  ConfigError config_error_ = ConfigError::none;
  Spec spec_{};
  planner::SolverOptions<Scalar> opt_{};
  typename Solver::WS ws_{};
  ActivePlan<Spec> plan_{};
  planner::Trajectory<P> scratch_{};
  ModeMachine modes_{LoopConfig{}.max_fallback_cycles};
  hal::LoopCounters counters_{};
  hal::Micros step_us_ = 100000;
  hal::Micros next_cycle_us_ = 0, next_tick_us_ = 0, last_start_us_ = 0;
  hal::Micros release_us_ = 0, staged_t0_us_ = 0;
  bool staged_ = false, staged_infeasible_ = false, ready_to_run_ = false;
  bool ws_holds_guess_ = false;    // ws_ has a finite strategy to warm-start from
  bool ws_guess_is_plan_ = false;  // ... and it is the executed plan's (times apply)
  bool resync_ = false, after_resync_ = false;
  bool cold_next_ = false;  // the last warm solve did not converge
  bool solved_ = false;     // this cycle called the solver
  planner::SolveStatus last_status_ = planner::SolveStatus::invalid_input;
  std::uint32_t last_solve_us_ = 0;
  std::uint32_t status_seq_ = 0, event_seq_ = 0, plan_seq_ = 0, states_seq_ = 0;
  // Members, not locals: a plan frame is 2 KiB, too much for an MCU's stack.
  hal::TrajectoryFrame plan_frame_{};
  hal::StatesFrame states_frame_{};
  // The ego's state as last trusted (a replan's x_0, a tick's measurement),
  // the executed plan's where a tick has none, and dead-reckoned in SAFE_STOP.
  double last_ego_[6] = {0, 0, 0, 0, 0, 0};
  hal::Command last_command_{};  // the last command written, if commanded_
  bool commanded_ = false;
  bool stopping_ = false;  // SAFE_STOP's commands have begun
  bool stop_side_chosen_ = false;
  double stop_lateral_m_ = 0.0;  // where across its lane SAFE_STOP stops (left +)
  double stop_offset_m_s2_ = 0.0;   // estimate_accel_offset's, this stop
  double stop_v_before_m_s_ = 0.0;  // the speed at the stop's last tick
  bool stop_v_known_ = false;       // ... and whether it was measured
  Scalar last_separation_m_ = Scalar(0), min_separation_m_ = Scalar(1e30);
};

}  // namespace vigil::firmware
