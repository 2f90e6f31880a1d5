#pragma once
// A plan as telemetry carries it: every agent's positions at kPlanKnots
// knots (a K-step horizon is too long for a fixed-size message, so it is
// sampled every ceil(K / (knots - 1)) steps, the last knot at K) and the
// adversarial windows converted to seconds.
#include "hal/telemetry.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::firmware {

template <typename Spec>
void fill_plan_frame(const Spec& spec, const planner::Trajectory<typename Spec::P>& traj,
                     hal::Micros step_us, hal::TrajectoryFrame& f) {
  using P = typename Spec::P;
  constexpr int K = P::K;
  constexpr int stride = (K + hal::kPlanKnots - 2) / (hal::kPlanKnots - 1);
  constexpr int knots = K / stride + 1 + (K % stride != 0 ? 1 : 0);
  static_assert(knots <= hal::kPlanKnots && P::N <= hal::kMaxAgents, "the frame holds the plan");
  f.players = std::uint8_t(P::N);
  f.knots = std::uint8_t(knots);
  f.knot_dt_us = std::uint32_t(hal::Micros(stride) * step_us);
  const double dt_s = double(spec.dt_s);
  for (int i = 0; i < P::N; ++i) {
    const int o = P::state_offset[i];
    hal::AgentPlan& a = f.agent[i];
    for (int n = 0; n < knots; ++n) {
      const int k = n * stride < K ? n * stride : K;
      a.x_m[n] = double(traj.x[k](o));
      a.y_m[n] = double(traj.x[k](o + 1));
    }
    a.adv_begin_s = spec.window[i].begin * dt_s;
    a.adv_end_s = spec.window[i].end * dt_s;
  }
}

}  // namespace vigil::firmware
