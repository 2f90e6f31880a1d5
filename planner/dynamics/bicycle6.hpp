#pragma once
// Car with augmented bicycle kinematics (math.md §2; heading from +y):
//   x = (p_x m, p_y m, theta rad, v m/s, phi rad, a m/s^2),  u = (omega rad/s, j m/s^3)
//   p_x' = v sin(theta), p_y' = v cos(theta), theta' = (v / L) tan(phi),
//   v' = a, phi' = omega, a' = j.
#include <Eigen/Core>
#include <cmath>

namespace vigil::planner {

template <typename Scalar_>
struct Bicycle6 {
  using Scalar = Scalar_;
  static constexpr int kStates = 6;
  static constexpr int kControls = 2;
  // Structure of f_x that the RK4 Jacobian exploits: rows kJacobianRows..
  // are zero, and f does not depend on the states before kFirstActiveState
  // (the position p_x, p_y).
  static constexpr int kJacobianRows = 4;
  static constexpr int kFirstActiveState = 2;
  static constexpr bool kHasSteering = true;
  static constexpr int kSteeringIndex = 4;
  static constexpr const char* kName = "bicycle6";
  using State = Eigen::Matrix<Scalar, kStates, 1>;
  using Control = Eigen::Matrix<Scalar, kControls, 1>;
  using StateJacobian = Eigen::Matrix<Scalar, kStates, kStates>;
  using ControlJacobian = Eigen::Matrix<Scalar, kStates, kControls>;

  Scalar wheelbase_m = Scalar(4);

  bool valid() const { return wheelbase_m > Scalar(0) && std::isfinite(wheelbase_m); }

  // What the derivative and its Jacobian at one point share: the trig of
  // theta and phi, computed once per RK4 stage.
  struct Partials {
    Scalar v, sin_theta, cos_theta, tan_phi;
  };

  State derivative(const State& x, const Control& u, Partials* p = nullptr) const {
    using std::cos;
    using std::sin;
    using std::tan;
    const Scalar s = sin(x(2)), c = cos(x(2)), t = tan(x(4));
    if (p) *p = Partials{x(3), s, c, t};
    State dx;
    dx << x(3) * s, x(3) * c, x(3) / wheelbase_m * t, x(5), u(0), u(1);
    return dx;
  }

  // f_x M for any M with kStates rows, using the 7 non-zeros of f_x.
  // The result keeps M's storage order (row-major M: contiguous rows).
  template <typename Derived>
  typename Derived::PlainObject times_jacobian(const Partials& p,
                                               const Eigen::MatrixBase<Derived>& M) const {
    typename Derived::PlainObject out;
    const Scalar sec2 = Scalar(1) + p.tan_phi * p.tan_phi;
    out.row(0) = (p.v * p.cos_theta) * M.row(2) + p.sin_theta * M.row(3);
    out.row(1) = (-p.v * p.sin_theta) * M.row(2) + p.cos_theta * M.row(3);
    out.row(2) = (p.tan_phi / wheelbase_m) * M.row(3) + (p.v * sec2 / wheelbase_m) * M.row(4);
    out.row(3) = M.row(5);
    out.row(4).setZero();
    out.row(5).setZero();
    return out;
  }

  // Analytic d(derivative)/dx; d(derivative)/du is constant (controls()).
  void jacobian(const State& x, StateJacobian& fx) const {
    using std::cos;
    using std::sin;
    using std::tan;
    const Scalar s = sin(x(2)), c = cos(x(2)), cphi = cos(x(4));
    fx.setZero();
    fx(0, 2) = x(3) * c;
    fx(0, 3) = s;
    fx(1, 2) = -x(3) * s;
    fx(1, 3) = c;
    fx(2, 3) = tan(x(4)) / wheelbase_m;
    fx(2, 4) = x(3) / (wheelbase_m * cphi * cphi);
    fx(3, 5) = Scalar(1);
  }

  static ControlJacobian control_jacobian() {
    ControlJacobian fu = ControlJacobian::Zero();
    fu(4, 0) = Scalar(1);
    fu(5, 1) = Scalar(1);
    return fu;
  }

  // u = -G x brings the actuator states to rest: phi and a decay at
  // rate_per_s (1/s), so the car straightens its wheels and holds its speed.
  using Gain = Eigen::Matrix<Scalar, kControls, kStates>;
  static Gain settling_gain(Scalar rate_per_s) {
    Gain G = Gain::Zero();
    G(0, 4) = rate_per_s;
    G(1, 5) = rate_per_s;
    return G;
  }
};

}  // namespace vigil::planner
