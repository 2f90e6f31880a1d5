#pragma once
// Constraint rows of math.md §5 as c(x) <= 0 with their gradients, and the
// augmented-Lagrangian penalty that the owner's cost gains for each.
#include <cmath>

#include "planner/costs/cost_terms.hpp"
#include "planner/costs/residual.hpp"
#include "planner/solver/game_spec.hpp"

namespace vigil::planner {

// c(x) of row `row` with its gradient in `c.grad` (c.value is c itself).
// `lane_point`, when given, is the nearest point of the owner's lane to its
// position, as term_residuals takes it.
template <typename Spec>
Residual<typename Spec::Scalar> constraint_value(
    const Spec& spec, const ConstraintRow<typename Spec::Scalar>& row,
    const typename Spec::P::State& x,
    const NearestPoint<typename Spec::Scalar>* lane_point = nullptr) {
  using Scalar = typename Spec::Scalar;
  using P = typename Spec::P;
  Residual<Scalar> c;
  const int oi = P::state_offset[row.owner];
  switch (row.kind) {
    case RowKind::proximity: {  // c = d_prox - |p_i - p_j|
      const int oj = P::state_offset[row.other];
      const Scalar dx = x(oi + kPx) - x(oj + kPx), dy = x(oi + kPy) - x(oj + kPy);
      const Scalar dist = std::sqrt(dx * dx + dy * dy);
      c.value = row.bound - dist;
      add_closing_gradient(c, oi, oj, dx, dy, dist);
      return c;
    }
    case RowKind::lane: {  // c = d_l(p) - d_lane, d_lane = row.bound
      const Eigen::Matrix<Scalar, 2, 1> p(x(oi + kPx), x(oi + kPy));
      const auto near =
          lane_point != nullptr ? *lane_point : nearest_point(spec.lanes[row.owner], p);
      c.value = near.distance_m - row.bound;
      if (near.distance_m > Scalar(0)) {
        c.add(oi + kPx, (p(0) - near.q(0)) / near.distance_m);
        c.add(oi + kPy, (p(1) - near.q(1)) / near.distance_m);
      }
      return c;
    }
    case RowKind::speed_min:
      c.value = row.bound - x(oi + kSpeed);
      c.add(oi + kSpeed, Scalar(-1));
      return c;
    case RowKind::speed_max:
      c.value = x(oi + kSpeed) - row.bound;
      c.add(oi + kSpeed, Scalar(1));
      return c;
    case RowKind::steer_min: {  // c = -phi_max - phi
      const int s = oi + P::steering_index[row.owner];
      c.value = -row.bound - x(s);
      c.add(s, Scalar(-1));
      return c;
    }
    case RowKind::steer_max: {
      const int s = oi + P::steering_index[row.owner];
      c.value = x(s) - row.bound;
      c.add(s, Scalar(1));
      return c;
    }
  }
  return c;
}

// The owner's augmented-Lagrangian term for one row and step (math.md §5):
//   1/2 mu max(0, c + lambda/mu)^2 - lambda^2 / (2 mu),
// added as the residual max(0, c + lambda/mu) with weight mu (Gauss-Newton).
// That drops mu max(0, c + lambda/mu) times c's own curvature: negative
// semidefinite for a proximity row, zero for the bounds, and for a lane row
// whose nearest lane point is a vertex the positive semidefinite
// (I - g g^T) / d of the distance to it.
// True when the hinge is active and the row's residual was added.
template <typename Scalar, typename Vec, typename Mat>
bool accumulate_penalty(const Residual<Scalar>& c, Scalar lambda, Scalar mu, Scalar& value, Vec* l,
                        Mat* Q) {
  Residual<Scalar> shifted = c;
  shifted.value = c.value + lambda / mu;
  value -= lambda * lambda / (Scalar(2) * mu);
  if (shifted.value <= Scalar(0)) return false;
  accumulate(shifted, mu, value, l, Q);
  return true;
}

}  // namespace vigil::planner
