#pragma once
// Joint states of the intersection game (scenarios.md §2) placed in known
// regimes of the cost terms, plus reference values of every term and
// constraint written straight from math.md §3-§5 (not from the planner's
// residual code), for the cost and constraint tests.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "../math_md_reference.hpp"
#include "planner/scenarios/intersection.hpp"
#include "planner/solver/game_spec.hpp"
#include "planner/solver/step_models.hpp"

namespace vigil::test {

constexpr int kK = 10;
constexpr int kAdvSteps = 5;  // non-ego window [0, 5): steps 0..4 adversarial
using Spec = planner::scenario::IntersectionSpec<double, kK>;
using P = Spec::P;
using State = P::State;
using Control = P::Control;
using Row = std::array<double, Spec::kMaxRows>;
constexpr int kN = P::n, kM = P::m;
// Ego car, left-turning car, pedestrian (math.md §1 layout, written out).
constexpr std::array<int, 3> kStateOffset{0, 6, 12};
constexpr std::array<int, 3> kControlOffset{0, 2, 4};
constexpr int kSteering = 4;  // phi within a car's state (math.md §2)

inline Spec make_spec() { return planner::scenario::intersection<double, kK>(kAdvSteps); }

// quadraticise, out of line. GCC 12 at -O3 inlining it into a frame that
// owns the Control flags the runtime-sized u->segment(...).dot(...) in
// step_models.hpp as reading past that Control (-Warray-bounds, an error
// under -Werror): a false positive, the segment never leaves the vector.
[[gnu::noinline]] inline void quadraticise_at(const Spec& spec, int k, const State& x,
                                              const Control* u, const Row* lambda, const Row* mu,
                                              planner::Order order, planner::QuadraticModel<P>& q,
                                              double backoff = 0.0) {
  planner::quadraticise(spec, k, x, u, lambda, mu, order, q, backoff);
}

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Where the left-turner sits on its 7-point lane.
enum class Spot {
  segment_interior,  // 0.4 m left of the middle of segment (-9,14)-(-7,12.5): inside the bend
  vertex,            // 0.5 m outside the bend at vertex (-9,14): nearest point is the vertex
};

inline Eigen::Vector2d spot_point(const Spec& spec, Spot spot) {
  const auto& pts = spec.lanes[1].points;
  const Eigen::Vector2d a = pts[2], v = pts[3], b = pts[4];
  if (spot == Spot::segment_interior) {
    const Eigen::Vector2d d = (b - v).normalized();
    return 0.5 * (v + b) + 0.4 * Eigen::Vector2d(-d(1), d(0));
  }
  // Right-hand normals of the two segments meeting at v; their bisector
  // points into the wedge where v itself is the nearest point.
  const Eigen::Vector2d d1 = (v - a).normalized(), d2 = (b - v).normalized();
  const Eigen::Vector2d outer = (Eigen::Vector2d(d1(1), -d1(0)) + Eigen::Vector2d(d2(1), -d2(0)));
  return v + 0.5 * outer.normalized();
}

// near: the ego within d_prox = 6 m of both others (the proximity hinge and
// rows are active). far: everyone > 6 m apart and within 0.6 m of their lane
// centres (every proximity and lane row satisfied). Positions jitter by
// +-5 cm; heading, speed (0.5..9.5 m/s), steering (+-0.6 rad) and
// acceleration are random.
inline State scene(std::mt19937& rng, const Spec& spec, Spot spot, bool near) {
  const Eigen::Vector2d ego = near ? Eigen::Vector2d(-4.0, 13.5) : Eigen::Vector2d(-2.3, -5.0);
  const Eigen::Vector2d walker = near ? Eigen::Vector2d(-4.5, 15.6) : Eigen::Vector2d(-20.0, 16.3);
  const Eigen::Vector2d turner = spot_point(spec, spot);
  const Eigen::Vector2d pos[3] = {ego, turner, walker};
  State x;
  for (int i = 0; i < 3; ++i) {
    const int o = kStateOffset[i];
    x(o + 0) = pos[i](0) + uniform(rng, -0.05, 0.05);
    x(o + 1) = pos[i](1) + uniform(rng, -0.05, 0.05);
    x(o + 2) = uniform(rng, -3.1, 3.1);
    x(o + 3) = uniform(rng, 0.5, 9.5);
    if (i < 2) {
      x(o + 4) = uniform(rng, -0.6, 0.6);
      x(o + 5) = uniform(rng, -3, 3);
    }
  }
  return x;
}

// The left-turner's nearest lane point is where `spot` says: strictly inside
// segment (-9,14)-(-7,12.5), or the vertex (-9,14) itself.
inline bool in_claimed_regime(const Spec& spec, const State& x, Spot spot) {
  const auto& lane = spec.lanes[1];
  const auto near = planner::nearest_point(lane, Eigen::Vector2d(x.segment<2>(kStateOffset[1])));
  const Eigen::Vector2d v = lane.points[3], b = lane.points[4];
  if (spot == Spot::vertex) return !near.interior && (near.q - v).norm() < 1e-12;
  const double t = (near.q - v).dot(b - v) / (b - v).squaredNorm();
  return near.interior && t > 0.1 && t < 0.9 &&
         std::abs((near.q - v).dot(Eigen::Vector2d(-(b - v)(1), (b - v)(0)))) < 1e-9;
}

inline Control random_control(std::mt19937& rng) {
  Control u;
  for (int j = 0; j < kM; ++j) u(j) = uniform(rng, -1, 1);
  return u;
}

inline Eigen::Vector2d position(const State& x, int player) {
  return x.segment<2>(kStateOffset[player]);
}

// One term's value at step k; math.md §4 decides activity from the term's
// kind: adversarial only before T_adv, cooperative proximity only after.
inline double reference_term(const Spec& spec, const planner::CostTerm<double>& t, int k,
                             const State& x) {
  using planner::TermKind;
  const int o = kStateOffset[t.player];
  const bool adversarial_now = k < kAdvSteps;
  switch (t.kind) {
    case TermKind::lane_centre: {
      const double d = distance_to_lane(spec.lanes[t.player], position(x, t.player));
      return 0.5 * t.weight * d * d;
    }
    case TermKind::speed:
      return 0.5 * t.weight * std::pow(x(o + 3) - t.ref, 2);
    case TermKind::state_ref:
      return 0.5 * t.weight * std::pow(x(o + t.state_index) - t.ref, 2);
    case TermKind::proximity: {
      if (adversarial_now) return 0;
      const double gap = (position(x, t.player) - position(x, t.other)).norm();
      return 0.5 * t.weight * std::pow(std::max(0.0, t.ref - gap), 2);
    }
    case TermKind::adversarial:
      if (!adversarial_now) return 0;
      return 0.5 * t.weight * (position(x, t.player) - position(x, t.other)).squaredNorm();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// c(x) of one row (math.md §5), <= 0 when met.
inline double reference_constraint(const Spec& spec, const planner::ConstraintRow<double>& row,
                                   const State& x) {
  return row_value_by_math_md(spec, row, x);
}

// 1/2 mu max(0, c + lambda/mu)^2 - lambda^2 / (2 mu)  (math.md §5).
inline double reference_penalty(double c, double lambda, double mu) {
  const double shifted = std::max(0.0, c + lambda / mu);
  return 0.5 * mu * shifted * shifted - lambda * lambda / (2 * mu);
}

// Sum of |every summand| of each g_i at step k: the scale of its round-off.
// (g_i itself can be near zero when a penalty's -lambda^2/(2 mu) cancels
// its quadratic part.)
inline std::array<double, 3> cost_magnitude(const Spec& spec, int k, const State& x,
                                            const Control* u, const Row& lambda, const Row& mu) {
  std::array<double, 3> sum{};
  for (int t = 0; t < spec.num_terms; ++t)
    sum[spec.terms[t].player] += reference_term(spec, spec.terms[t], k, x);
  if (u != nullptr)
    for (int j = 0; j < kM; ++j) sum[j / 2] += 0.5 * spec.input_weight(j) * (*u)(j) * (*u)(j);
  for (int r = 0; r < spec.num_rows; ++r) {
    const double c = reference_constraint(spec, spec.rows[r], x);
    sum[spec.rows[r].owner] +=
        reference_penalty(c, lambda[r], mu[r]) + lambda[r] * lambda[r] / mu[r];
  }
  return sum;
}

// Multipliers with every row's shifted value c + lambda/mu in [0.2, 1]: every
// penalty is active, each with lambda > 0 and its own mu in [1, 50].
inline void active_multipliers(std::mt19937& rng, const Spec& spec, const State& x, Row& lambda,
                               Row& mu) {
  lambda.fill(0);
  mu.fill(1);
  for (int r = 0; r < spec.num_rows; ++r) {
    const double c = reference_constraint(spec, spec.rows[r], x);
    mu[r] = uniform(rng, 1, 50);
    lambda[r] = mu[r] * (std::max(0.0, -c) + uniform(rng, 0.2, 1.0));
  }
}

}  // namespace vigil::test
