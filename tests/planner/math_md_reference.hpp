#pragma once
// Constraint rows written straight from math.md §2 and §5 (not from the
// planner's residual code), for tests that check the planner against them:
// the state layout is x, y, theta, v, then a car's phi.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/costs/polyline.hpp"
#include "planner/solver/game_spec.hpp"

namespace vigil::test {

// d_l(p): distance to the nearest point on any segment (math.md §3).
inline double distance_to_lane(const planner::Polyline<double>& lane, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s + 1 < lane.count; ++s) {
    const Eigen::Vector2d a = lane.points[s], ab = lane.points[s + 1] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - a - t * ab).norm());
  }
  return best;
}

// c(x) of one row, <= 0 when met.
template <typename Spec, typename State>
double row_value_by_math_md(const Spec& spec, const planner::ConstraintRow<double>& row,
                            const State& x) {
  using planner::RowKind;
  using P = typename Spec::P;
  constexpr int kSpeed = 3, kSteering = 4;
  const int o = P::state_offset[row.owner];
  const Eigen::Vector2d p(x(o), x(o + 1));
  switch (row.kind) {
    case RowKind::proximity: {
      const int q = P::state_offset[row.other];
      return row.bound - (p - Eigen::Vector2d(x(q), x(q + 1))).norm();
    }
    case RowKind::lane:
      return distance_to_lane(spec.lanes[row.owner], p) - row.bound;
    case RowKind::speed_min:
      return row.bound - x(o + kSpeed);
    case RowKind::speed_max:
      return x(o + kSpeed) - row.bound;
    case RowKind::steer_min:
      return -row.bound - x(o + kSteering);
    case RowKind::steer_max:
      return x(o + kSteering) - row.bound;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace vigil::test
