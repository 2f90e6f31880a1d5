#pragma once
// The discrete map x_{k+1} = f(x_k, u_k) with u held over dt, and its exact
// derivative (math.md §1: the linearisation differentiates through the RK4
// stages, so ILQ converges to an equilibrium of the game it rolls out).
#include <Eigen/Core>
#include <cstdint>

namespace vigil::planner {

enum class Integrator : std::uint8_t { rk4, euler };

constexpr const char* to_string(Integrator i) { return i == Integrator::rk4 ? "rk4" : "euler"; }

struct Discretisation {
  Integrator integrator = Integrator::rk4;
  int substeps = 1;
};

// One sub-step of length h_s. When A and B are non-null they receive
// d x_next / d x and d x_next / d u.
template <typename Model>
void integrate_substep(const Model& model, Integrator method, typename Model::Scalar h_s,
                       const typename Model::State& x, const typename Model::Control& u,
                       typename Model::State& x_next, typename Model::StateJacobian* A,
                       typename Model::ControlJacobian* B) {
  using Scalar = typename Model::Scalar;
  using StateJacobian = typename Model::StateJacobian;
  using ControlJacobian = typename Model::ControlJacobian;
  const ControlJacobian fu = Model::control_jacobian();
  const bool jac = A != nullptr && B != nullptr;

  if (method == Integrator::euler) {
    x_next = x + h_s * model.derivative(x, u);
    if (jac) {
      StateJacobian fx;
      model.jacobian(x, fx);
      *A = StateJacobian::Identity() + h_s * fx;
      *B = h_s * fu;
    }
    return;
  }

  // RK4 stages with the chain rule carried on the joint Jacobian
  // D_s = d k_s / d(x, u) (n x (n+m)):  D_s = f_x(x_s) (E + c_s D_{s-1}) + [0 f_u],
  // E = [I 0]. f_x is applied through the model's sparse product, which
  // combines rows: row-major storage keeps each row one contiguous run of
  // n+m scalars, so those combinations vectorise (column-major, every row
  // access is strided; the Jacobian took about twice the instructions).
  constexpr int n = Model::kStates, m = Model::kControls;
  using Joint = Eigen::Matrix<Scalar, n, n + m, Eigen::RowMajor>;
  const Scalar half = Scalar(0.5) * h_s;
  typename Model::Partials p1{}, p2{}, p3{}, p4{};
  typename Model::Partials* const no = nullptr;
  const auto k1 = model.derivative(x, u, jac ? &p1 : no);
  const typename Model::State x2 = x + half * k1;
  const auto k2 = model.derivative(x2, u, jac ? &p2 : no);
  const typename Model::State x3 = x + half * k2;
  const auto k3 = model.derivative(x3, u, jac ? &p3 : no);
  const typename Model::State x4 = x + h_s * k3;
  const auto k4 = model.derivative(x4, u, jac ? &p4 : no);
  x_next = x + (h_s / Scalar(6)) * (k1 + Scalar(2) * k2 + Scalar(2) * k3 + k4);
  if (!jac) return;

  // E + c D in place of D: c D plus the identity on the diagonal of the
  // state columns (the same sum as E + c D, so the same rounding).
  const auto lift = [](Scalar c, Joint& d) {
    d *= c;
    d.template leftCols<n>().diagonal().array() += Scalar(1);
  };
  const auto stage = [&](const typename Model::Partials& p, Joint& d) {
    d = model.times_jacobian(p, d);
    d.template rightCols<m>() += fu;
  };
  Joint d = Joint::Zero();
  d.template leftCols<n>().setIdentity();
  stage(p1, d);
  Joint sum = d;
  lift(half, d);
  stage(p2, d);
  Joint mid = d;
  lift(half, d);
  stage(p3, d);
  mid += d;
  sum += Scalar(2) * mid;
  lift(h_s, d);
  stage(p4, d);
  sum += d;
  sum *= h_s / Scalar(6);
  *A = StateJacobian::Identity() + sum.template leftCols<n>();
  *B = sum.template rightCols<m>();
}

// The full step over dt_s in `disc.substeps` sub-steps.
template <typename Model>
void discrete_step(const Model& model, const Discretisation& disc, typename Model::Scalar dt_s,
                   const typename Model::State& x, const typename Model::Control& u,
                   typename Model::State& x_next, typename Model::StateJacobian* A = nullptr,
                   typename Model::ControlJacobian* B = nullptr) {
  using Scalar = typename Model::Scalar;
  const Scalar h_s = dt_s / Scalar(disc.substeps);
  if (disc.substeps == 1) {
    integrate_substep(model, disc.integrator, h_s, x, u, x_next, A, B);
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
