#pragma once
// Residuals of the cost terms of math.md §3 at one step, and when they are
// active (§4).
#include <cmath>

#include "planner/costs/polyline.hpp"
#include "planner/costs/residual.hpp"
#include "planner/solver/game_spec.hpp"

namespace vigil::planner {

// Position, heading and speed sit at offsets 0..3 of both models.
constexpr int kPx = 0, kPy = 1, kHeading = 2, kSpeed = 3;

// Adds the gradient of -|p_i - p_j| (the residual of the proximity term and
// row) to r: minus the unit vector from j to i on i's position, plus it on
// j's. Coincident players have no such vector; +x stands in, so there the
// term keeps its value and its push apart instead of vanishing.
template <typename Scalar>
void add_closing_gradient(Residual<Scalar>& r, int oi, int oj, Scalar dx, Scalar dy, Scalar dist) {
  const bool apart = dist > Scalar(0);
  const Scalar ux = apart ? dx / dist : Scalar(1), uy = apart ? dy / dist : Scalar(0);
  r.add(oi + kPx, -ux);
  r.add(oi + kPy, -uy);
  r.add(oj + kPx, ux);
  r.add(oj + kPy, uy);
}

template <typename Scalar>
bool term_active(const CostTerm<Scalar>& t, int k, const Window& owner_window) {
  switch (t.phase) {
    case Phase::always:
      return true;
    case Phase::adversarial:
      return owner_window.contains(k);
    case Phase::cooperative:
      return !owner_window.contains(k);
  }
  return false;
}

// Fills `out` with the residuals of term t at joint state x; none when the
// term is inactive at this state (the proximity hinge outside d_prox).
// `lane_point`, when given, is the nearest point of t.player's lane to its
// position (a caller that also needs it for the lane row finds it once).
template <typename Spec>
void term_residuals(const Spec& spec, const CostTerm<typename Spec::Scalar>& t,
                    const typename Spec::P::State& x, ResidualPair<typename Spec::Scalar>& out,
                    const NearestPoint<typename Spec::Scalar>* lane_point = nullptr) {
  using Scalar = typename Spec::Scalar;
  using P = typename Spec::P;
  out.count = 0;
  const int oi = P::state_offset[t.player];
  switch (t.kind) {
    case TermKind::lane_centre: {
      const Eigen::Matrix<Scalar, 2, 1> p(x(oi + kPx), x(oi + kPy));
      const auto near =
          lane_point != nullptr ? *lane_point : nearest_point(spec.lanes[t.player], p);
      if (near.interior) {
        // Signed distance n.(p - q): affine across the segment, so exact.
        auto& r = out.next();
        r.value = near.normal.dot(p - near.q);
        r.add(oi + kPx, near.normal(0));
        r.add(oi + kPy, near.normal(1));
      } else {
        // At a vertex d^2 = |p - q|^2 with q fixed: two affine residuals.
        auto& rx = out.next();
        rx.value = p(0) - near.q(0);
        rx.add(oi + kPx, Scalar(1));
        auto& ry = out.next();
        ry.value = p(1) - near.q(1);
        ry.add(oi + kPy, Scalar(1));
      }
      return;
    }
    case TermKind::speed: {
      auto& r = out.next();
      r.value = x(oi + kSpeed) - t.ref;
      r.add(oi + kSpeed, Scalar(1));
      return;
    }
    case TermKind::state_ref: {
      auto& r = out.next();
      r.value = x(oi + t.state_index) - t.ref;
      r.add(oi + t.state_index, Scalar(1));
      return;
    }
    case TermKind::proximity: {
      const int oj = P::state_offset[t.other];
      const Scalar dx = x(oi + kPx) - x(oj + kPx), dy = x(oi + kPy) - x(oj + kPy);
      const Scalar dist = std::sqrt(dx * dx + dy * dy);
      if (!(dist < t.ref)) return;
      auto& r = out.next();  // r = d_prox - |p_i - p_j| > 0
      r.value = t.ref - dist;
      add_closing_gradient(r, oi, oj, dx, dy, dist);
      return;
    }
    case TermKind::adversarial: {
      const int oj = P::state_offset[t.other];
      auto& rx = out.next();
      rx.value = x(oi + kPx) - x(oj + kPx);
      rx.add(oi + kPx, Scalar(1));
      rx.add(oj + kPx, Scalar(-1));
      auto& ry = out.next();
      ry.value = x(oi + kPy) - x(oj + kPy);
      ry.add(oi + kPy, Scalar(1));
      ry.add(oj + kPy, Scalar(-1));
      return;
    }
  }
}

}  // namespace vigil::planner
