#pragma once
// The ego's own rows (lane, speed, steering) at their worst over steps 1..K:
// a plan that keeps them is one the ego's car can drive, whatever the
// coupling rows say. Shared by the host tools that print it.
#include <array>

#include "planner/solver/constraint_state.hpp"

namespace vigil::planner {

template <typename Spec, typename Traj>
double ego_own_violation(const Spec& spec, const Traj& traj) {
  std::array<typename Spec::Scalar, Spec::kMaxRows> row_max{};
  max_violation(spec, traj, 1, &row_max);
  double worst = -1e300;
  for (int r = 0; r < spec.num_rows; ++r)
    if (spec.rows[r].owner == 0 && spec.rows[r].kind != RowKind::proximity && row_max[r] > worst)
      worst = double(row_max[r]);
  return worst;
}

}  // namespace vigil::planner
