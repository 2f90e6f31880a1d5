#pragma once
// The discrete map x_{k+1} = f(x_k, u_k) with u held over dt, and its exact
// derivative (math.md §1: the linearisation differentiates through the RK4
// stages, so ILQ converges to an equilibrium of the game it rolls out).
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace vigil::planner {

enum class Integrator : std::uint8_t { rk4, euler };

constexpr const char* to_string(Integrator i) { return i == Integrator::rk4 ? "rk4" : "euler"; }

struct Discretisation {
  Integrator integrator = Integrator::rk4;
  int substeps = 1;
};

// What an RK4 sub-step's Jacobian needs of its four stages: the model's
// partials (trig) at each. A rollout that keeps them lets the linearisation
// at the same (x, u) skip re-evaluating the stages (rk4_jacobian).
template <typename Model>
using Rk4Partials = std::array<typename Model::Partials, 4>;

// x_next by one RK4 sub-step of length h_s; `p` (if non-null) receives the
// stages' partials.
template <typename Model>
void rk4_substep(const Model& model, typename Model::Scalar h_s, const typename Model::State& x,
                 const typename Model::Control& u, typename Model::State& x_next,
                 Rk4Partials<Model>* p) {
  using Scalar = typename Model::Scalar;
  const Scalar half = Scalar(0.5) * h_s;
  typename Model::Partials* const no = nullptr;
  const auto k1 = model.derivative(x, u, p ? &(*p)[0] : no);
  const typename Model::State x2 = x + half * k1;
  const auto k2 = model.derivative(x2, u, p ? &(*p)[1] : no);
  const typename Model::State x3 = x + half * k2;
  const auto k3 = model.derivative(x3, u, p ? &(*p)[2] : no);
  const typename Model::State x4 = x + h_s * k3;
  const auto k4 = model.derivative(x4, u, p ? &(*p)[3] : no);
  x_next = x + (h_s / Scalar(6)) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4);
}

// d x_next / d x and d x_next / d u of one RK4 sub-step, from its stages'
// partials (rk4_substep).
//
// The chain rule is carried on the joint Jacobian D_s = d k_s / d(x, u)
// (n x (n+m)):  D_s = f_x(x_s) (E + c_s D_{s-1}) + [0 f_u], E = [I 0]. f_x
// is applied through the model's sparse product, which combines rows:
// row-major storage keeps each row one contiguous run, so those combinations
// vectorise (column-major, every row access is strided).
//
// Only a block of D_s is carried: f_x is zero below row kJacobianRows, so
// those rows of D_s are f_u's for every stage, and f does not depend on
// the states before kFirstActiveState (the position), so those columns of
// D_s are zero. The entries dropped are exact zeros and constants, and the
// rest go through the same sums as the full matrices: the same bits.
template <typename Model>
void rk4_jacobian(const Model& model, typename Model::Scalar h_s, const Rk4Partials<Model>& p,
                  typename Model::StateJacobian& A, typename Model::ControlJacobian& B) {
  using Scalar = typename Model::Scalar;
  const typename Model::ControlJacobian fu = Model::control_jacobian();
  constexpr int n = Model::kStates, m = Model::kControls;
  constexpr int r = Model::kJacobianRows, c0 = Model::kFirstActiveState, w = n + m - c0;
  static_assert(r >= 1 && r <= n && c0 >= 0 && c0 < n, "model's Jacobian structure");
  using Lifted = Eigen::Matrix<Scalar, n, w, Eigen::RowMajor>;     // E + c D, columns c0..
  using Active = Eigen::Matrix<Scalar, r, w, Eigen::RowMajor>;     // D, rows 0..r-1, columns c0..
  using Fixed = Eigen::Matrix<Scalar, n - r, w, Eigen::RowMajor>;  // D, rows r.., every stage
  const Scalar half = Scalar(0.5) * h_s;
  Fixed fixed = Fixed::Zero();
  fixed.template rightCols<m>() = fu.template bottomRows<n - r>();
  // E + c D: c D plus the identity in the state columns (the same sum as
  // E + c D, so the same rounding). Both lambdas always inlined: g++ -O2
  // kept them out of line, and their matrices went through memory (~13 %
  // of this function's instructions).
  const auto lift = [&](Scalar c, const Active& d) __attribute__((always_inline)) {
    Lifted M;
    M.template topRows<r>() = c * d;
    M.template bottomRows<n - r>() = c * fixed;
    for (int s = c0; s < n; ++s) M(s, s - c0) += Scalar(1);
    return M;
  };
  const auto stage = [&](const typename Model::Partials& ps, const Lifted& M)
      __attribute__((always_inline)) {
    Active d = model.times_jacobian(ps, M).template topRows<r>();
    d.template rightCols<m>() += fu.template topRows<r>();
    return d;
  };
  Lifted E = Lifted::Zero();
  for (int s = c0; s < n; ++s) E(s, s - c0) = Scalar(1);
  Active d = stage(p[0], E);
  Active sum = d;
  d = stage(p[1], lift(half, d));
  Active mid = d;
  d = stage(p[2], lift(half, d));
  mid += d;
  sum += Scalar(2) * mid;
  d = stage(p[3], lift(h_s, d));
  sum += d;
  sum *= h_s / Scalar(6);
  const Fixed sum_fixed = (h_s / Scalar(6)) * (fixed + Scalar(2) * (fixed + fixed) + fixed);
  A.setIdentity();
  A.template block<r, n - c0>(0, c0) += sum.template leftCols<n - c0>();
  A.template block<n - r, n - c0>(r, c0) += sum_fixed.template leftCols<n - c0>();
  B.template topRows<r>() = sum.template rightCols<m>();
  B.template bottomRows<n - r>() = sum_fixed.template rightCols<m>();
}

// One sub-step of length h_s. When A and B are non-null they receive
// d x_next / d x and d x_next / d u.
template <typename Model>
void integrate_substep(const Model& model, Integrator method, typename Model::Scalar h_s,
                       const typename Model::State& x, const typename Model::Control& u,
                       typename Model::State& x_next, typename Model::StateJacobian* A,
                       typename Model::ControlJacobian* B, Rk4Partials<Model>* stages = nullptr) {
  using StateJacobian = typename Model::StateJacobian;
  const bool jac = A != nullptr && B != nullptr;
  if (method == Integrator::euler) {
    x_next = x + h_s * model.derivative(x, u);
    if (jac) {
      StateJacobian fx;
      model.jacobian(x, fx);
      *A = StateJacobian::Identity() + h_s * fx;
      *B = h_s * Model::control_jacobian();
    }
    return;
  }
  Rk4Partials<Model> local{};
  Rk4Partials<Model>* const p = stages ? stages : jac ? &local : nullptr;
  rk4_substep(model, h_s, x, u, x_next, p);
  if (jac) rk4_jacobian(model, h_s, *p, *A, *B);
}

// The full step over dt_s in `disc.substeps` sub-steps. `stages` receives
// the RK4 stages' partials when the step is one RK4 sub-step, the only case
// in which they determine its linearisation (rk4_jacobian); otherwise it is
// left alone.
template <typename Model>
void discrete_step(const Model& model, const Discretisation& disc, typename Model::Scalar dt_s,
                   const typename Model::State& x, const typename Model::Control& u,
                   typename Model::State& x_next, typename Model::StateJacobian* A = nullptr,
                   typename Model::ControlJacobian* B = nullptr,
                   Rk4Partials<Model>* stages = nullptr) {
  using Scalar = typename Model::Scalar;
  const Scalar h_s = dt_s / Scalar(disc.substeps);
  if (disc.substeps == 1) {
    integrate_substep(model, disc.integrator, h_s, x, u, x_next, A, B,
                      disc.integrator == Integrator::rk4 ? stages : nullptr);
    return;
  }
  const bool jac = A != nullptr && B != nullptr;
  typename Model::State xs = x;
  typename Model::StateJacobian As;
  typename Model::ControlJacobian Bs;
  if (jac) {
    A->setIdentity();
    B->setZero();
  }
  for (int s = 0; s < disc.substeps; ++s) {
    typename Model::State xn;
    integrate_substep(model, disc.integrator, h_s, xs, u, xn, jac ? &As : nullptr,
                      jac ? &Bs : nullptr);
    if (jac) {
      const typename Model::StateJacobian A_prev = *A;
      const typename Model::ControlJacobian B_prev = *B;
      *A = As.lazyProduct(A_prev);
      *B = As.lazyProduct(B_prev) + Bs;
    }
    xs = xn;
  }
  x_next = xs;
}

}  // namespace vigil::planner
