// Constraint rows c(x) <= 0 (math.md §5) and their augmented-Lagrangian
// penalty: signs and values as the math states them (the reference code got
// lane and speed signs wrong, math.md §8), gradients against central
// differences, and the step at which penalties start.
#include <gtest/gtest.h>

#include <random>

#include "finite_difference.hpp"
#include "intersection_scenes.hpp"
#include "planner/constraints/constraint_rows.hpp"
#include "planner/solver/step_models.hpp"

namespace vigil::test {
namespace {

using planner::RowKind;

int find_row(const Spec& spec, RowKind kind, int owner, int other = -1) {
  for (int r = 0; r < spec.num_rows; ++r)
    if (spec.rows[r].kind == kind && spec.rows[r].owner == owner && spec.rows[r].other == other)
      return r;
  return -1;
}

Eigen::Matrix<double, kN, 1> dense(const planner::Residual<double>& c) {
  Eigen::Matrix<double, kN, 1> g = Eigen::Matrix<double, kN, 1>::Zero();
  for (int a = 0; a < c.count; ++a) g(c.index[a]) += c.grad[a];
  return g;
}

// Hand-computed: ego at the origin doing 5 m/s with phi = 0.2 rad, the
// left-turner 5 m away at (3, 4), the pedestrian 10 m away.
TEST(ConstraintRows, EgoRowValuesHaveTheSignsOfMathMd) {
  const Spec spec = make_spec();
  State x = State::Zero();
  x.segment<6>(0) << 0, 0, 0, 5, 0.2, 0;
  x.segment<6>(6) << 3, 4, 0, 0, 0, 0;
  x.segment<4>(12) << 0, 10, 0, 0;
  const struct {
    RowKind kind;
    int other;
    double c;
  } expected[] = {
      {RowKind::proximity, 1, 6.0 - 5.0},  // inside d_prox: violated
      {RowKind::proximity, 2, 6.0 - 10.0},
      {RowKind::lane, -1, 2.0 - 2.5},        // 2 m from the lane x = -2
      {RowKind::speed_min, -1, 0.0 - 5.0},   // v_min - v
      {RowKind::speed_max, -1, 5.0 - 12.0},  // v - v_max
      {RowKind::steer_min, -1, -0.6 - 0.2},
      {RowKind::steer_max, -1, 0.2 - 0.6},
  };
  for (const auto& e : expected) {
    const int r = find_row(spec, e.kind, 0, e.other);
    ASSERT_GE(r, 0) << "ego row of kind " << int(e.kind) << " missing";
    EXPECT_NEAR(planner::constraint_value(spec, spec.rows[r], x).value, e.c, 1e-12) << "row " << r;
  }
}

TEST(ConstraintRows, ValuesMatchMathMdAtRandomScenes) {
  const Spec spec = make_spec();
  std::mt19937 rng(31);
  for (const Spot spot : {Spot::segment_interior, Spot::vertex})
    for (const bool near : {true, false})
      for (int s = 0; s < 10; ++s) {
        const State x = scene(rng, spec, spot, near);
        for (int r = 0; r < spec.num_rows; ++r)
          EXPECT_NEAR(planner::constraint_value(spec, spec.rows[r], x).value,
                      reference_constraint(spec, spec.rows[r], x), 1e-12)
              << "row " << r;
      }
}

// c is O(10) and its curvature at most 1/d^2 ~ 4 (d >= 0.4 m from the lane
// or the other player): FD error ~ eps * 10 / h + h^2 * 4 / 6 ~ 2e-9.
TEST(ConstraintRows, GradientsMatchFiniteDifference) {
  const Spec spec = make_spec();
  std::mt19937 rng(32);
  for (const Spot spot : {Spot::segment_interior, Spot::vertex})
    for (const bool near : {true, false})
      for (int s = 0; s < 10; ++s) {
        const State x = scene(rng, spec, spot, near);
        for (int r = 0; r < spec.num_rows; ++r) {
          const auto& row = spec.rows[r];
          const auto fd = central_gradient<kN>(
              [&](const State& y) { return planner::constraint_value(spec, row, y).value; }, x);
          EXPECT_TRUE(matrices_near(dense(planner::constraint_value(spec, row, x)), fd, 1e-7))
              << "row " << r << " (kind " << int(row.kind) << ", owner " << int(row.owner)
              << "), sample " << s;
        }
      }
}

// 1/2 mu max(0, c + lambda/mu)^2 - lambda^2/(2 mu), by hand: c = 0.3,
// lambda = 2, mu = 10 gives 1/2 10 0.5^2 - 0.2 = 1.05, gradient
// mu 0.5 dc = 5 dc, Hessian mu dc dc'.
TEST(ConstraintRows, PenaltyIsTheAugmentedLagrangianTerm) {
  planner::Residual<double> c;
  c.add(1, 2.0);
  Eigen::Vector3d l;
  Eigen::Matrix3d Q;
  auto run = [&](double c_value, double lambda, double mu) {
    c.value = c_value;
    double value = 0;
    l.setZero();
    Q.setZero();
    planner::accumulate_penalty(c, lambda, mu, value, &l, &Q);
    return value;
  };
  EXPECT_NEAR(run(0.3, 2, 10), 1.05, 1e-14);
  EXPECT_NEAR(l(1), 10.0, 1e-14);
  EXPECT_NEAR(Q(1, 1), 40.0, 1e-14);
  EXPECT_EQ(l(0) + l(2) + Q(0, 0) + Q(2, 2), 0.0);
  // Satisfied by more than lambda/mu: only the constant -lambda^2/(2 mu).
  EXPECT_NEAR(run(-1.0, 2, 10), -0.2, 1e-14);
  EXPECT_TRUE(l.isZero(0.0));
  EXPECT_TRUE(Q.isZero(0.0));
  // lambda = 0 and satisfied: nothing at all; violated: the plain quadratic.
  EXPECT_EQ(run(-0.5, 0, 10), 0.0);
  EXPECT_NEAR(run(0.5, 0, 10), 1.25, 1e-14);
  EXPECT_NEAR(l(1), 10.0, 1e-14);
}

// A scene near a polyline vertex with every row's multiplier active.
struct PenalisedScene {
  Spec spec = make_spec();
  State x;
  Control u;
  Row lambda, mu;
  explicit PenalisedScene(unsigned seed) {
    std::mt19937 rng(seed);
    x = scene(rng, spec, Spot::vertex, true);
    u = random_control(rng);
    active_multipliers(rng, spec, x, lambda, mu);
  }
};

// x_0 is given, so its multipliers would change nothing the players choose:
// penalties enter quadraticise from step 1 on (step_models.hpp).
TEST(ConstraintRows, PenaltiesEnterFromStepOne) {
  const PenalisedScene s(33);
  const Spec& spec = s.spec;
  const State& x = s.x;
  const Row &lambda = s.lambda, &mu = s.mu;
  const Control& u = s.u;
  planner::QuadraticModel<P> with, without;
  for (const int k : {0, 1}) {
    quadraticise_at(spec, k, x, &u, &lambda, &mu, planner::Order::gradient, with);
    quadraticise_at(spec, k, x, &u, static_cast<const Row*>(nullptr),
                    static_cast<const Row*>(nullptr), planner::Order::gradient, without);
    for (int i = 0; i < P::N; ++i) {
      double penalty = 0;
      for (int r = 0; r < spec.num_rows; ++r)
        if (spec.rows[r].owner == i)
          penalty +=
              reference_penalty(reference_constraint(spec, spec.rows[r], x), lambda[r], mu[r]);
      ASSERT_GT(std::abs(penalty), 1e-3) << "the test needs a visible penalty";
      EXPECT_NEAR(with.value[i] - without.value[i], k == 0 ? 0.0 : penalty,
                  1e-10 * (1 + std::abs(with.value[i])))
          << "player " << i << ", step " << k;
      if (k == 0) {
        EXPECT_EQ(with.l[i], without.l[i]);
      }
    }
  }
}

// The solver's margin (SolverOptions::constraint_backoff): every row's
// penalty is the augmented-Lagrangian term of c + backoff, so a row met by
// less than the margin still pulls.
TEST(ConstraintRows, BackoffShiftsEveryRowsPenalty) {
  const PenalisedScene s(34);
  const double backoff = 0.05;
  planner::QuadraticModel<P> shifted, plain;
  quadraticise_at(s.spec, 1, s.x, &s.u, &s.lambda, &s.mu, planner::Order::gradient, shifted,
                  backoff);
  quadraticise_at(s.spec, 1, s.x, &s.u, &s.lambda, &s.mu, planner::Order::gradient, plain);
  for (int i = 0; i < P::N; ++i) {
    double change = 0;
    for (int r = 0; r < s.spec.num_rows; ++r)
      if (s.spec.rows[r].owner == i) {
        const double c = reference_constraint(s.spec, s.spec.rows[r], s.x);
        change += reference_penalty(c + backoff, s.lambda[r], s.mu[r]) -
                  reference_penalty(c, s.lambda[r], s.mu[r]);
      }
    ASSERT_GT(std::abs(change), 1e-3) << "the test needs a visible change, player " << i;
    EXPECT_NEAR(shifted.value[i] - plain.value[i], change, 1e-10 * (1 + std::abs(plain.value[i])))
        << "player " << i;
  }
}

}  // namespace
}  // namespace vigil::test
