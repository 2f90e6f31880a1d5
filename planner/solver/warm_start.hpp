#pragma once
// Receding horizon (math.md §7): move the last solution forward by the steps
// that have elapsed, so the next solve starts from it.
#include <algorithm>

#include "planner/solver/game_spec.hpp"
#include "planner/solver/step_models.hpp"
#include "planner/solver/workspace.hpp"

namespace vigil::planner {

// Absolute windows are fixed in world time and slide toward step 0;
// relative windows keep their place in the new horizon.
template <typename Spec>
void shift_windows(Spec& spec, int shift_steps) {
  if (spec.anchor != WindowAnchor::absolute) return;
  for (auto& w : spec.window) {
    w.begin = std::max(0, w.begin - shift_steps);
    w.end = std::max(0, w.end - shift_steps);
  }
}

// x_k <- x_{k+s}, u_k <- u_{k+s}, P_k <- P_{k+s}, lambda_k <- lambda_{k+s}.
// The s steps past the old horizon coast open-loop (zero input, zero gain):
// the old plan says nothing about them. Their states are that coasting, so
// the plan is one the dynamics can follow (the warm start's rollout is
// compared with it).
template <typename Spec, typename WS>
void shift_solution(Spec& spec, WS& ws, int shift_steps) {
  using Scalar = typename Spec::Scalar;
  constexpr int K = Spec::P::K;
  const int s = std::max(0, shift_steps);
  for (int k = 0; k <= K; ++k) ws.solution.x[k] = ws.solution.x[std::min(k + s, K)];
  for (int k = 0; k < K; ++k) {
    if (k + s < K) {
      ws.solution.u[k] = ws.solution.u[k + s];
      ws.gain[k] = ws.gain[k + s];
    } else {
      ws.solution.u[k].setZero();
      ws.gain[k].setZero();
      joint_step(spec, ws.solution.x[k], ws.solution.u[k], ws.solution.x[k + 1],
                 static_cast<LinearModel<typename Spec::P>*>(nullptr));
    }
  }
  for (int k = 0; k <= K; ++k) {
    if (k + s <= K)
      ws.lambda[k] = ws.lambda[k + s];
    else
      ws.lambda[k].fill(Scalar(0));
  }
  shift_windows(spec, s);
}

}  // namespace vigil::planner
