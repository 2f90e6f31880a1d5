#pragma once
// A plan the game could not make feasible gives up distance to the imagined
// adversary. It may not give it up to what the others are expected to do:
// each other road user, predicted keeping its lane at its measured speed
// (planner/control/benign_prediction.hpp), must stay as far from the ego's
// planned path as the ego's proximity row with it asks, or as far as it is
// now where that is less. Without this, the closed loop at infeasible games
// was one draw of the rounding: a change of 1e-14 in the LQ step turned a
// cooperative oncoming car from passed into hit (issue 2's notes).
#include <algorithm>
#include <cmath>

#include "planner/solver/game_spec.hpp"

namespace vigil::firmware {

template <typename Traj>
double ego_distance_m(const Traj& a, const Traj& b, int k, int other_offset) {
  const double dx = double(a.x[k](0) - b.x[k](other_offset));
  const double dy = double(a.x[k](1) - b.x[k](other_offset + 1));
  return std::sqrt(dx * dx + dy * dy);
}

// plan.x[0] must be spec.x0; `prediction` holds the others' benign
// prediction over `steps` (only their part is read).
template <typename Spec, typename Traj>
bool keeps_clear_of_prediction(const Spec& spec, const Traj& plan, const Traj& prediction,
                               int steps, double tolerance_m) {
  using P = typename Spec::P;
  steps = std::min(steps, P::K);
  for (int r = 0; r < spec.num_rows; ++r) {
    const auto& row = spec.rows[r];
    if (row.owner != 0 || row.kind != planner::RowKind::proximity) continue;
    const int o = P::state_offset[row.other];
    const double now_m = ego_distance_m(plan, prediction, 0, o);
    const double required_m = std::min(double(row.bound), now_m) - tolerance_m;
    for (int k = 1; k <= steps; ++k)
      if (ego_distance_m(plan, prediction, k, o) < required_m) return false;
  }
  return true;
}

}  // namespace vigil::firmware
