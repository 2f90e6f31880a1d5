#pragma once
// The built-in world of the firmware targets: every agent moves by the
// planner's own models, integrated at 1 ms with RK4. The ego follows the
// loop's commands; the others keep their lanes at their reference speeds
// (cooperative drivers) and never see the ego's plan.
//
// Lockstep on command stamps: a command stamped t first carries the world
// from the previous stamp to t under the previous commands, so the motion
// does not depend on how late the loop served the tick. A read returns the
// world at the last stamp (one command period of sensor latency).
#include <array>
#include <cmath>

#include "hal/actuator.hpp"
#include "hal/clock.hpp"
#include "hal/vehicle_state.hpp"
#include "planner/control/benign_prediction.hpp"
#include "planner/core/static_for.hpp"
#include "planner/dynamics/integrator.hpp"
#include "planner/solver/game_spec.hpp"

namespace vigil::firmware {

template <typename Spec>
class KinematicPlant final : public hal::VehicleStateSource, public hal::ActuatorSink {
 public:
  using P = typename Spec::P;
  using Scalar = typename P::Scalar;
  static constexpr hal::Micros kStepUs = 1000;
  static_assert(P::N <= hal::kMaxAgents, "more players than the HAL carries");

  // The world stands still until the first command: a planner that is not
  // yet in control moves nothing, however long its start-up took.
  void reset(const Spec& spec, const hal::Clock& clock) {
    clock_ = &clock;
    spec_ = spec;
    t_us_ = 0;
    started_ = false;
    ego_u_ = {0, 0};
    min_separation_m_ = 1e30;
    state_ = spec.x0;
    for (int i = 0; i < P::N; ++i) v_ref_[i] = double(planner::speed_reference(spec, i));
    bends_ = planner::control::lane_bends_of(spec);
  }

  bool read(hal::VehicleStates& out) override {
    out.count = P::N;
    planner::static_for<P::N>([&](auto I) {
      constexpr int i = I, oi = P::state_offset[i], ni = P::state_dim[i];
      hal::AgentState& a = out.agent[i];
      a.stamp_us = started_ ? t_us_ : clock_->now_us();
      a.valid = true;
      a.dim = ni;
      for (int s = 0; s < ni; ++s) a.x[s] = double(state_(oi + s));
    });
    return true;
  }

  void write(const hal::Command& c) override {
    if (!started_) {
      started_ = true;
      t_us_ = c.stamp_us;
    }
    while (t_us_ + kStepUs <= c.stamp_us) step();
    ego_u_ = {c.steer_rate_rad_s, c.jerk_m_s3};
  }

  const typename P::State& state() const { return state_; }
  hal::Micros time_us() const { return t_us_; }

  // Closest approach of the ego to any other agent so far (m), sampled at 1 ms.
  double min_separation_m() const { return min_separation_m_; }

 private:
  void step() {
    const Scalar h = Scalar(double(kStepUs) * 1e-6);
    planner::static_for<P::N>([&](auto I) {
      constexpr int i = I, oi = P::state_offset[i];
      using M = typename P::template Model<i>;
      const typename M::State xi = state_.template segment<M::kStates>(oi);
      const typename M::Control ui = control<i, M>(xi);
      typename M::State xn;
      planner::integrate_substep(std::get<i>(spec_.models), planner::Integrator::rk4, h, xi, ui, xn,
                                 static_cast<typename M::StateJacobian*>(nullptr),
                                 static_cast<typename M::ControlJacobian*>(nullptr));
      state_.template segment<M::kStates>(oi) = xn;
    });
    t_us_ += kStepUs;
    for (int i = 1; i < P::N; ++i) {
      const int o = P::state_offset[i];
      const double dx = double(state_(0) - state_(o)), dy = double(state_(1) - state_(o + 1));
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d < min_separation_m_) min_separation_m_ = d;
    }
  }

  template <int I, typename M>
  typename M::Control control(const typename M::State& xi) const {
    typename M::Control u;
    if constexpr (I == 0) {
      u << Scalar(ego_u_[0]), Scalar(ego_u_[1]);
    } else {
      u = planner::control::keep_lane_control<I>(spec_, xi, v_ref_[I], bends_[I]);
    }
    return u;
  }

  const hal::Clock* clock_ = nullptr;
  Spec spec_{};
  hal::Micros t_us_ = 0;
  bool started_ = false;
  typename P::State state_ = P::State::Zero();
  std::array<double, P::N> v_ref_{};
  planner::control::GameLaneBends<Spec> bends_{};
  std::array<double, 2> ego_u_{0, 0};
  double min_separation_m_ = 1e30;
};

}  // namespace vigil::firmware
