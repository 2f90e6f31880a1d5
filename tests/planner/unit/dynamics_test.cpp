// The vehicle models and their discrete maps (math.md §1-§2): every analytic
// Jacobian against central finite differences of the function it claims to
// differentiate, at random states in the operating envelope.
#include <gtest/gtest.h>

#include <random>

#include "finite_difference.hpp"
#include "planner/dynamics/bicycle6.hpp"
#include "planner/dynamics/integrator.hpp"
#include "planner/dynamics/players.hpp"
#include "planner/dynamics/unicycle4.hpp"
#include "planner/solver/game_spec.hpp"
#include "planner/solver/step_models.hpp"

namespace vigil::planner {
namespace {

using test::central_jacobian;
using test::matrices_near;

// Round-off of a central difference at h = 1e-6 on values of size <= ~30
// (positions, dt = 0.1) is ~eps * 30 / h = 7e-9; truncation h^2 f''' / 6 is
// far smaller. 1e-7 (scaled by max(1, |entry|)) leaves margin and is still
// orders of magnitude below any wrong term (a missing sec^2 at phi = 0.6 is 0.5).
constexpr double kFdTol = 1e-7;
constexpr double kDt = 0.1;
constexpr double kPi = 3.14159265358979323846;

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// States in the envelope of math.md §2 / §5: steering within +-0.6 rad,
// speeds 0..10 m/s, headings all round.
Bicycle6<double>::State random_state(std::mt19937& rng, const Bicycle6<double>&) {
  Bicycle6<double>::State x;
  x << uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -kPi, kPi), uniform(rng, 0, 10),
      uniform(rng, -0.6, 0.6), uniform(rng, -3, 3);
  return x;
}
Unicycle4<double>::State random_state(std::mt19937& rng, const Unicycle4<double>&) {
  Unicycle4<double>::State x;
  x << uniform(rng, -20, 20), uniform(rng, -20, 20), uniform(rng, -kPi, kPi), uniform(rng, 0, 10);
  return x;
}
template <typename Model>
typename Model::Control random_control(std::mt19937& rng) {
  typename Model::Control u;
  u << uniform(rng, -0.5, 0.5), uniform(rng, -2, 2);
  return u;
}

// A wheelbase other than the default 4 m, so a hard-coded L would show.
template <typename Model>
Model make_model() {
  return Model{};
}
template <>
Bicycle6<double> make_model<Bicycle6<double>>() {
  Bicycle6<double> b;
  b.wheelbase_m = 2.7;
  return b;
}

template <typename Model>
class ModelTest : public ::testing::Test {};
using Models = ::testing::Types<Bicycle6<double>, Unicycle4<double>>;
TYPED_TEST_SUITE(ModelTest, Models);

constexpr int kSamples = 25;

TYPED_TEST(ModelTest, JacobiansMatchFiniteDifferenceOfDerivative) {
  using M = TypeParam;
  const M model = make_model<M>();
  std::mt19937 rng(7);
  for (int s = 0; s < kSamples; ++s) {
    const typename M::State x = random_state(rng, model);
    const typename M::Control u = random_control<M>(rng);
    typename M::StateJacobian fx;
    model.jacobian(x, fx);
    const auto fd_x = central_jacobian<M::kStates, M::kStates>(
        [&](const typename M::State& y) { return model.derivative(y, u); }, x);
    EXPECT_TRUE(matrices_near(fx, fd_x, kFdTol))
        << "f_x at sample " << s << ", x = " << x.transpose();
    const auto fd_u = central_jacobian<M::kStates, M::kControls>(
        [&](const typename M::Control& v) { return model.derivative(x, v); }, u);
    EXPECT_TRUE(matrices_near(M::control_jacobian(), fd_u, kFdTol)) << "f_u at sample " << s;
  }
}

// RK4 stages use the sparse product; it must be the dense f_x M exactly
// (up to the re-association of a few products).
TYPED_TEST(ModelTest, TimesJacobianEqualsDenseProduct) {
  using M = TypeParam;
  constexpr int n = M::kStates, m = M::kControls;
  const M model = make_model<M>();
  std::mt19937 rng(11);
  for (int s = 0; s < kSamples; ++s) {
    const typename M::State x = random_state(rng, model);
    typename M::Partials p{};
    model.derivative(x, random_control<M>(rng), &p);
    typename M::StateJacobian fx;
    model.jacobian(x, fx);
    const Eigen::Matrix<double, n, n + m> joint = Eigen::Matrix<double, n, n + m>::Random();
    const Eigen::Matrix<double, n, 1> column = Eigen::Matrix<double, n, 1>::Random();
    EXPECT_TRUE(matrices_near(model.times_jacobian(p, joint), (fx * joint).eval(), 1e-13));
    EXPECT_TRUE(matrices_near(model.times_jacobian(p, column), (fx * column).eval(), 1e-13));
  }
}

// math.md §1: A and B are the exact derivative of the discrete map that
// the rollout uses, for every integrator and sub-step count.
TYPED_TEST(ModelTest, DiscreteStepJacobiansMatchFiniteDifferenceOfTheMap) {
  using M = TypeParam;
  using State = typename M::State;
  using Control = typename M::Control;
  const M model = make_model<M>();
  const Discretisation schemes[] = {
      {Integrator::rk4, 1}, {Integrator::rk4, 3}, {Integrator::euler, 1}, {Integrator::euler, 2}};
  std::mt19937 rng(13);
  for (const Discretisation& disc : schemes) {
    for (int s = 0; s < kSamples; ++s) {
      const State x = random_state(rng, model);
      const Control u = random_control<M>(rng);
      State x_next, x_plain;
      typename M::StateJacobian A;
      typename M::ControlJacobian B;
      discrete_step(model, disc, kDt, x, u, x_next, &A, &B);
      // The rollout steps without Jacobians: it must land on the same point.
      discrete_step(model, disc, kDt, x, u, x_plain);
      EXPECT_EQ(x_next, x_plain);

      auto map_x = [&](const State& y) {
        State out;
        discrete_step(model, disc, kDt, y, u, out);
        return out;
      };
      auto map_u = [&](const Control& v) {
        State out;
        discrete_step(model, disc, kDt, x, v, out);
        return out;
      };
      const auto what = ::testing::Message()
                        << to_string(disc.integrator) << " x" << disc.substeps << ", sample " << s;
      EXPECT_TRUE(matrices_near(A, central_jacobian<M::kStates, M::kStates>(map_x, x), kFdTol))
          << "A, " << what;
      EXPECT_TRUE(matrices_near(B, central_jacobian<M::kStates, M::kControls>(map_u, u), kFdTol))
          << "B, " << what;
    }
  }
}

// The Euler form is what the reference code (wrongly) pairs with an RK4
// rollout (math.md §1); on a turning car it is measurably not the RK4 A.
TEST(DiscreteStep, Rk4JacobianDiffersFromEulerForm) {
  const Bicycle6<double> car = make_model<Bicycle6<double>>();
  Bicycle6<double>::State x;
  x << 0, 0, 0.3, 8, 0.4, 1;
  const Bicycle6<double>::Control u(0.2, 0.5);
  Bicycle6<double>::State xn;
  Bicycle6<double>::StateJacobian A_rk4, A_euler;
  Bicycle6<double>::ControlJacobian B_rk4, B_euler;
  discrete_step(car, {Integrator::rk4, 1}, kDt, x, u, xn, &A_rk4, &B_rk4);
  discrete_step(car, {Integrator::euler, 1}, kDt, x, u, xn, &A_euler, &B_euler);
  EXPECT_GT((A_rk4 - A_euler).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_GT((B_rk4 - B_euler).cwiseAbs().maxCoeff(), 1e-3);
}

// joint_step on a car + pedestrian: each player's block is its own model's
// discrete step (at the spec's wheelbase and discretisation), and the joint
// map is decoupled, so its full FD Jacobian is block diagonal.
TEST(JointStep, BlocksAreThePerModelStepsAndTheJointMapIsBlockDiagonal) {
  using Car = Bicycle6<double>;
  using Walker = Unicycle4<double>;
  using P = Players<double, 4, Car, Walker>;
  GameSpec<P> spec;
  spec.dt_s = kDt;
  spec.discretisation = {Integrator::rk4, 2};
  std::get<0>(spec.models).wheelbase_m = 2.7;
  std::mt19937 rng(17);
  for (int s = 0; s < kSamples; ++s) {
    P::State x;
    P::Control u;
    x << random_state(rng, Car{}), random_state(rng, Walker{});
    u << random_control<Car>(rng), random_control<Walker>(rng);
    P::State x_next;
    LinearModel<P> lin;
    joint_step(spec, x, u, x_next, &lin);

    Car::State car_next;
    Car::StateJacobian A0;
    Car::ControlJacobian B0;
    discrete_step(std::get<0>(spec.models), spec.discretisation, kDt, Car::State(x.head<6>()),
                  Car::Control(u.head<2>()), car_next, &A0, &B0);
    Walker::State walker_next;
    Walker::StateJacobian A1;
    Walker::ControlJacobian B1;
    discrete_step(Walker{}, spec.discretisation, kDt, Walker::State(x.tail<4>()),
                  Walker::Control(u.tail<2>()), walker_next, &A1, &B1);
    EXPECT_EQ(x_next.head<6>(), car_next);
    EXPECT_EQ(x_next.tail<4>(), walker_next);
    EXPECT_EQ(std::get<0>(lin.A), A0);
    EXPECT_EQ(std::get<0>(lin.B), B0);
    EXPECT_EQ(std::get<1>(lin.A), A1);
    EXPECT_EQ(std::get<1>(lin.B), B1);

    Eigen::Matrix<double, P::n, P::n> A = Eigen::Matrix<double, P::n, P::n>::Zero();
    A.topLeftCorner<6, 6>() = A0;
    A.bottomRightCorner<4, 4>() = A1;
    Eigen::Matrix<double, P::n, P::m> B = Eigen::Matrix<double, P::n, P::m>::Zero();
    B.topLeftCorner<6, 2>() = B0;
    B.bottomRightCorner<4, 2>() = B1;
    auto map_x = [&](const P::State& y) {
      P::State out;
      joint_step(spec, y, u, out, static_cast<LinearModel<P>*>(nullptr));
      return out;
    };
    auto map_u = [&](const P::Control& v) {
      P::State out;
      joint_step(spec, x, v, out, static_cast<LinearModel<P>*>(nullptr));
      return out;
    };
    EXPECT_TRUE(matrices_near(A, central_jacobian<P::n, P::n>(map_x, x), kFdTol)) << "sample " << s;
    EXPECT_TRUE(matrices_near(B, central_jacobian<P::n, P::m>(map_u, u), kFdTol)) << "sample " << s;
  }
}

// The sweep linearises from the stage partials its rollout recorded
// (joint_linearisation): the same A and B, to the bit, as linearising at
// the same (x, u) from scratch, and the recording rollout's x_next is the
// plain one's. With sub-steps nothing is recorded (records_stages).
TEST(JointStep, LinearisationFromRecordedStagesIsBitIdentical) {
  using Car = Bicycle6<double>;
  using Walker = Unicycle4<double>;
  using P = Players<double, 4, Car, Walker>;
  GameSpec<P> spec;
  spec.dt_s = kDt;
  std::get<0>(spec.models).wheelbase_m = 2.7;
  ASSERT_TRUE(records_stages(spec));
  std::mt19937 rng(23);
  for (int s = 0; s < kSamples; ++s) {
    P::State x;
    P::Control u;
    x << random_state(rng, Car{}), random_state(rng, Walker{});
    u << random_control<Car>(rng), random_control<Walker>(rng);
    P::State plain, recorded;
    LinearModel<P> full, from_stages;
    P::StagePartials stages;
    joint_step(spec, x, u, plain, &full);
    joint_step(spec, x, u, recorded, static_cast<LinearModel<P>*>(nullptr), &stages);
    joint_linearisation(spec, stages, from_stages);
    EXPECT_EQ(recorded, plain) << "sample " << s;
    EXPECT_EQ(std::get<0>(from_stages.A), std::get<0>(full.A)) << "sample " << s;
    EXPECT_EQ(std::get<0>(from_stages.B), std::get<0>(full.B)) << "sample " << s;
    EXPECT_EQ(std::get<1>(from_stages.A), std::get<1>(full.A)) << "sample " << s;
    EXPECT_EQ(std::get<1>(from_stages.B), std::get<1>(full.B)) << "sample " << s;
  }
  spec.discretisation = {Integrator::rk4, 2};
  EXPECT_FALSE(records_stages(spec));
  spec.discretisation = {Integrator::euler, 1};
  EXPECT_FALSE(records_stages(spec));
}

}  // namespace
}  // namespace vigil::planner
