// Every player's stage cost g_i, its gradients and its Hessians as
// `quadraticise` builds them (math.md §3-§5, §6.3), on the intersection game:
// values against math.md's formulas, gradients against central differences
// of the values, Hessians against the exact Hessian where the residuals are
// affine and against the Gauss-Newton form of FD residual Jacobians elsewhere.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "finite_difference.hpp"
#include "intersection_scenes.hpp"
#include "planner/constraints/constraint_rows.hpp"
#include "planner/costs/cost_terms.hpp"
#include "planner/lq/lq_decoupled_step.hpp"
#include "planner/solver/step_models.hpp"

namespace vigil::test {
namespace {

using planner::Order;
using planner::QuadraticModel;
using planner::RowKind;
using planner::TermKind;

constexpr int kCoopStep = 7;  // outside [0, 5)
constexpr int kAdvStep = 2;   // inside it
constexpr int kSamples = 8;

std::array<double, P::N> values(const Spec& spec, int k, const State& x, const Control* u,
                                const Row* lambda, const Row* mu) {
  QuadraticModel<P> q;
  quadraticise_at(spec, k, x, u, lambda, mu, Order::value, q);
  return q.value;
}

// Central-difference round-off is ~eps M / h = 2e-10 M, M the sum of the
// |summands| of g_i (cost_magnitude; up to ~1e4 with w = 2500 lane weights
// and penalties); truncation h^2 g''' / 6 is below 1e-11 here. 1e-8 (1 + M)
// is 50x that, and far below the O(w) error of any wrong factor, sign or index.
double gradient_tol(double magnitude) { return 1e-8 * (1 + magnitude); }

// math.md §4 by kind: the pull toward the ego before T_adv, the
// cooperative proximity hinge after it, everything else always.
bool phase_on(const planner::CostTerm<double>& term, int k) {
  if (term.kind == TermKind::adversarial) return k < kAdvSteps;
  if (term.kind == TermKind::proximity) return k >= kAdvSteps;
  return true;
}

// Every term switched on at step k has a residual (only the proximity hinge
// can have none: outside d_prox), so the checks cover all of them.
bool all_phase_terms_active(const Spec& spec, int k, const State& x) {
  planner::ResidualPair<double> res;
  for (int t = 0; t < spec.num_terms; ++t) {
    if (!phase_on(spec.terms[t], k)) continue;
    planner::term_residuals(spec, spec.terms[t], x, res);
    if (res.count == 0) return false;
  }
  return true;
}

void expect_gradients_match(const Spec& spec, int k, const State& x, const Control* u,
                            const Row* lambda, const Row* mu, const std::string& what) {
  QuadraticModel<P> q;
  quadraticise_at(spec, k, x, u, lambda, mu, Order::gradient, q);
  const auto magnitude = cost_magnitude(spec, k, x, u, *lambda, *mu);
  for (int i = 0; i < P::N; ++i) {
    const double tol = gradient_tol(magnitude[i]);
    const auto fd_x = central_gradient<kN>(
        [&](const State& y) { return values(spec, k, y, u, lambda, mu)[i]; }, x);
    EXPECT_TRUE(matrices_near(q.l[i], fd_x, tol)) << what << ", l of player " << i;
    if (u == nullptr) continue;
    const auto fd_u = central_gradient<kM>(
        [&](const Control& v) { return values(spec, k, x, &v, lambda, mu)[i]; }, *u);
    // g_i depends on u_i only, and r holds each player's d g_i / d u_i in joint order.
    for (int j = 0; j < P::N; ++j) {
      const auto fd_j = fd_u.segment<2>(kControlOffset[j]);
      if (j == i)
        EXPECT_TRUE(matrices_near(q.r.segment<2>(kControlOffset[i]), fd_j, tol))
            << what << ", r of player " << i;
      else
        EXPECT_TRUE(matrices_near(fd_j, Eigen::Vector2d::Zero(), tol))
            << what << ", g_" << i << " depends on u_" << j;
    }
  }
  if (u == nullptr) {
    EXPECT_TRUE(q.r.isZero(0.0)) << what << ": no controls at the terminal step";
  }
}

TEST(StageCost, ValuesFollowMathMdInEveryPhase) {
  const Spec spec = make_spec();
  std::mt19937 rng(21);
  for (const Spot spot : {Spot::segment_interior, Spot::vertex})
    for (const bool near : {true, false})
      for (int k = 0; k <= kK; ++k) {
        const State x = scene(rng, spec, spot, near);
        const Control u = random_control(rng);
        Row lambda, mu;
        active_multipliers(rng, spec, x, lambda, mu);
        const Control* uk = k < kK ? &u : nullptr;
        const auto got = values(spec, k, x, uk, &lambda, &mu);
        std::array<double, P::N> want{};
        for (int t = 0; t < spec.num_terms; ++t)
          want[spec.terms[t].player] += reference_term(spec, spec.terms[t], k, x);
        if (uk != nullptr)
          for (int j = 0; j < kM; ++j) want[j / 2] += 0.5 * spec.input_weight(j) * u(j) * u(j);
        if (k >= 1)  // x_0 is fixed: no penalties at step 0 (step_models.hpp)
          for (int r = 0; r < spec.num_rows; ++r)
            want[spec.rows[r].owner] +=
                reference_penalty(reference_constraint(spec, spec.rows[r], x), lambda[r], mu[r]);
        for (int i = 0; i < P::N; ++i)
          EXPECT_NEAR(got[i], want[i], 1e-10 * (1 + std::abs(want[i])))
              << "player " << i << ", step " << k << (near ? ", near" : ", far");
      }
}

// Two players at the same point: the proximity term and row keep their
// value there (d_prox, the limit as they close in) and a unit push apart.
// Before 2026-12-23 the term vanished at exactly zero distance, so J_i
// jumped by 1/2 w d_prox^2, and the row lost its gradient.
TEST(StageCost, ProximityTermAndRowHoldAtCoincidentPlayers) {
  const Spec spec = make_spec();
  std::mt19937 rng(5);
  State x = scene(rng, spec, Spot::segment_interior, true);
  for (int t = 0; t < spec.num_terms; ++t) {
    const auto& term = spec.terms[t];
    if (term.kind != TermKind::proximity) continue;
    const int oi = kStateOffset[term.player], oj = kStateOffset[term.other];
    for (const double gap_m : {1e-9, 0.0}) {
      SCOPED_TRACE(testing::Message() << "term " << t << ", gap " << gap_m << " m");
      State at = x;
      at(oj) = at(oi) + gap_m;
      at(oj + 1) = at(oi + 1);
      planner::ResidualPair<double> r;
      planner::term_residuals(spec, term, at, r);
      ASSERT_EQ(r.count, 1);
      EXPECT_NEAR(r.r[0].value, term.ref, 1e-8);
      double norm2 = 0;
      for (int a = 0; a < r.r[0].count; ++a) norm2 += r.r[0].grad[a] * r.r[0].grad[a];
      EXPECT_NEAR(norm2, 2.0, 1e-12);  // a unit vector on each player
    }
  }
  for (int row = 0; row < spec.num_rows; ++row) {
    const auto& rw = spec.rows[row];
    if (rw.kind != RowKind::proximity) continue;
    State at = x;
    const int oi = kStateOffset[rw.owner], oj = kStateOffset[rw.other];
    at(oj) = at(oi);
    at(oj + 1) = at(oi + 1);
    const auto c = planner::constraint_value(spec, rw, at);
    EXPECT_EQ(c.value, rw.bound) << "row " << row;
    EXPECT_EQ(c.count, 4) << "row " << row;
  }
}

// The cooperative step has the proximity hinge inside d_prox; the
// adversarial step has the pull toward the ego; the terminal step has no
// controls. Penalties: all active with lambda > 0, or every other lambda
// zero (those rows then count only if violated).
TEST(StageCost, GradientsMatchFiniteDifferenceOfValue) {
  const Spec spec = make_spec();
  std::mt19937 rng(22);
  for (const Spot spot : {Spot::segment_interior, Spot::vertex})
    for (const int k : {kAdvStep, kCoopStep, kK})
      for (const bool some_zero : {false, true})
        for (int s = 0; s < kSamples; ++s) {
          const State x = scene(rng, spec, spot, true);
          ASSERT_TRUE(all_phase_terms_active(spec, k, x)) << "step " << k;
          ASSERT_TRUE(in_claimed_regime(spec, x, spot));
          const Control u = random_control(rng);
          Row lambda, mu;
          active_multipliers(rng, spec, x, lambda, mu);
          if (some_zero)
            for (int r = 1; r < spec.num_rows; r += 2) lambda[r] = 0;
          const std::string what = std::string(spot == Spot::vertex ? "vertex" : "interior") +
                                   ", step " + std::to_string(k) + ", sample " + std::to_string(s) +
                                   (some_zero ? ", some lambda = 0" : "");
          expect_gradients_match(spec, k, x, k < kK ? &u : nullptr, &lambda, &mu, what);
        }
}

// Only affine residuals are active (lane centre on a segment interior or at a
// vertex with its point fixed, speed, state references, adversarial pull,
// speed and steering penalties; proximity and lane rows satisfied with
// lambda = 0, hinge outside d_prox): each g_i is exactly quadratic near x, so
// its second central difference is exact up to round-off eps |g| / h^2
// (h = 1e-3: 2e-10 M, M as in gradient_tol), and Q must equal it.
TEST(StageCost, HessianIsExactWhereResidualsAreAffine) {
  Spec spec = make_spec();
  spec.state_regularisation = 0;  // damping is not part of g_i
  spec.control_regularisation = 0;
  std::mt19937 rng(23);
  for (const Spot spot : {Spot::segment_interior, Spot::vertex})
    for (const int k : {kAdvStep, kCoopStep})
      for (int s = 0; s < kSamples; ++s) {
        const State x = scene(rng, spec, spot, false);
        ASSERT_TRUE(in_claimed_regime(spec, x, spot));
        const Control u = random_control(rng);
        Row lambda, mu;
        active_multipliers(rng, spec, x, lambda, mu);
        for (int r = 0; r < spec.num_rows; ++r) {
          const RowKind kind = spec.rows[r].kind;
          if (kind == RowKind::proximity || kind == RowKind::lane) {
            ASSERT_LT(reference_constraint(spec, spec.rows[r], x), 0) << "row " << r;
            lambda[r] = 0;
          }
        }
        QuadraticModel<P> q;
        quadraticise_at(spec, k, x, &u, &lambda, &mu, Order::hessian, q);
        const auto magnitude = cost_magnitude(spec, k, x, &u, lambda, mu);
        for (int i = 0; i < P::N; ++i) {
          const double tol = 2e-9 * (1 + magnitude[i]);
          const auto H = central_hessian<kN>(
              [&](const State& y) { return values(spec, k, y, &u, &lambda, &mu)[i]; }, x);
          EXPECT_TRUE(matrices_near(q.Q[i], H, tol))
              << "Q of player " << i << ", step " << k << ", sample " << s;
          const auto Hu = central_hessian<kM>(
              [&](const Control& v) { return values(spec, k, x, &v, &lambda, &mu)[i]; }, u);
          Eigen::Matrix<double, kM, kM> R_i = Eigen::Matrix<double, kM, kM>::Zero();
          R_i.block<2, 2>(kControlOffset[i], kControlOffset[i]) =
              q.R.segment<2>(kControlOffset[i]).asDiagonal();
          EXPECT_TRUE(matrices_near(R_i, Hu, tol)) << "R of player " << i << ", step " << k;
        }
      }
}

// With the proximity hinge and the proximity and lane rows active, Q_i is
// the Gauss-Newton sum over active residuals r of w J_r' J_r (math.md §3),
// with J_r here from central differences of the residual values.
TEST(StageCost, HessianIsGaussNewtonOfResidualJacobians) {
  Spec spec = make_spec();
  spec.state_regularisation = 0;
  spec.control_regularisation = 0;
  std::mt19937 rng(24);
  planner::ResidualPair<double> res, res_y;
  for (const Spot spot : {Spot::segment_interior, Spot::vertex})
    for (const int k : {kAdvStep, kCoopStep})
      for (int s = 0; s < kSamples; ++s) {
        const State x = scene(rng, spec, spot, true);
        ASSERT_TRUE(all_phase_terms_active(spec, k, x));
        ASSERT_TRUE(in_claimed_regime(spec, x, spot));
        const Control u = random_control(rng);
        Row lambda, mu;
        active_multipliers(rng, spec, x, lambda, mu);
        std::array<Eigen::Matrix<double, kN, kN>, P::N> want;
        for (auto& W : want) W.setZero();
        for (int t = 0; t < spec.num_terms; ++t) {
          const auto& term = spec.terms[t];
          if (!phase_on(term, k)) continue;
          planner::term_residuals(spec, term, x, res);
          for (int a = 0; a < res.count; ++a) {
            const auto J = central_gradient<kN>(
                [&](const State& y) {
                  planner::term_residuals(spec, term, y, res_y);
                  return res_y.count == res.count ? res_y.r[a].value
                                                  : std::numeric_limits<double>::quiet_NaN();
                },
                x);
            want[term.player] += term.weight * J * J.transpose();
          }
        }
        for (int r = 0; r < spec.num_rows; ++r) {
          const auto& row = spec.rows[r];
          if (reference_constraint(spec, row, x) + lambda[r] / mu[r] <= 0) continue;
          const auto J = central_gradient<kN>(
              [&](const State& y) { return planner::constraint_value(spec, row, y).value; }, x);
          want[row.owner] += mu[r] * J * J.transpose();
        }
        QuadraticModel<P> q;
        quadraticise_at(spec, k, x, &u, &lambda, &mu, Order::hessian, q);
        // J_r has FD error ~1e-9 (residuals are O(10), curvature O(1/d^2));
        // times weights up to 2500 that is < 1e-5 absolute on entries of O(w).
        for (int i = 0; i < P::N; ++i)
          EXPECT_TRUE(matrices_near(q.Q[i], want[i], 1e-7))
              << "player " << i << ", step " << k << ", sample " << s;
      }
}

// Regularisation damps the LQ step only (game_spec.hpp): it shifts Q and R
// and leaves g_i and its gradients alone.
TEST(StageCost, RegularisationEntersHessiansOnly) {
  const Spec damped = make_spec();
  ASSERT_GT(damped.state_regularisation, 0);
  ASSERT_GT(damped.control_regularisation, 0);
  Spec plain = damped;
  plain.state_regularisation = 0;
  plain.control_regularisation = 0;
  std::mt19937 rng(25);
  const State x = scene(rng, damped, Spot::vertex, true);
  const Control u = random_control(rng);
  Row lambda, mu;
  active_multipliers(rng, damped, x, lambda, mu);
  QuadraticModel<P> qd, qp;
  quadraticise_at(damped, kCoopStep, x, &u, &lambda, &mu, Order::hessian, qd);
  quadraticise_at(plain, kCoopStep, x, &u, &lambda, &mu, Order::hessian, qp);
  for (int i = 0; i < P::N; ++i) {
    EXPECT_EQ(qd.value[i], qp.value[i]);
    EXPECT_EQ(qd.l[i], qp.l[i]);
    const Eigen::Matrix<double, kN, kN> shift =
        damped.state_regularisation * Eigen::Matrix<double, kN, kN>::Identity();
    EXPECT_TRUE(matrices_near(qd.Q[i], (qp.Q[i] + shift).eval(), 1e-14));
  }
  EXPECT_EQ(qd.r, qp.r);
  EXPECT_TRUE(matrices_near(qd.R, (qp.R.array() + damped.control_regularisation).matrix(), 1e-14));
}

// The coupling quadraticise records as it adds terms is what the LQ step
// would read off the Q_i's off-diagonal blocks, in every regime: the ego
// near both others or far from them, in either phase, with the rows' hinges
// active or not, and with a two-player term's weight zero (the blind
// left turner: its terms add nothing, so they couple nothing).
TEST(StageCost, RecordedCouplingIsWhatTheHessiansCouple) {
  std::mt19937 rng(26);
  std::array<int, 1u << P::N> seen{};
  for (const bool blind : {false, true}) {
    Spec spec = make_spec();
    if (blind)
      for (int t = 0; t < spec.num_terms; ++t)
        if (spec.terms[t].player == 1 && spec.terms[t].other >= 0) spec.terms[t].weight = 0;
    for (const bool near : {false, true})
      for (const int k : {kAdvStep, kCoopStep})
        for (const bool rows_on : {false, true})
          for (int s = 0; s < kSamples; ++s) {
            const State x = scene(rng, spec, Spot::vertex, near);
            const Control u = random_control(rng);
            Row lambda, mu;
            active_multipliers(rng, spec, x, lambda, mu);
            if (!rows_on) lambda.fill(0);
            QuadraticModel<P> q;
            quadraticise_at(spec, k, x, &u, &lambda, &mu, Order::hessian, q);
            ASSERT_NE(q.coupling, QuadraticModel<P>::kUnknown);
            unsigned scanned = 0;
            for (int i = 0; i < P::N; ++i) scanned = planner::coupled_players<P>(q.Q[i], scanned);
            EXPECT_EQ(q.coupling, scanned) << "near " << near << ", step " << k << ", rows "
                                           << rows_on << ", blind " << blind << ", sample " << s;
            ++seen[scanned];
          }
  }
  // The regimes reach no coupling, ego-pedestrian only, and all three.
  EXPECT_GT(seen[0], 0);
  EXPECT_GT(seen[0b101], 0);
  EXPECT_GT(seen[0b111], 0);
  // A model built without Hessians records nothing.
  QuadraticModel<P> q;
  const Spec spec = make_spec();
  quadraticise_at(spec, kCoopStep, scene(rng, spec, Spot::vertex, true), nullptr, nullptr, nullptr,
                  Order::gradient, q);
  EXPECT_EQ(q.coupling, QuadraticModel<P>::kUnknown);
}

}  // namespace
}  // namespace vigil::test
