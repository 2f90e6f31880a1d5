#pragma once
// Pedestrian as a unicycle (math.md §2; heading from +y):
//   x = (p_x m, p_y m, theta rad, v m/s),  u = (omega rad/s, a m/s^2)
//   p_x' = v sin(theta), p_y' = v cos(theta), theta' = omega, v' = a.
#include <Eigen/Core>
#include <cmath>

namespace vigil::planner {

template <typename Scalar_>
struct Unicycle4 {
  using Scalar = Scalar_;
  static constexpr int kStates = 4;
  static constexpr int kControls = 2;
  // Structure of f_x that the RK4 Jacobian exploits: rows kJacobianRows..
  // are zero, and f does not depend on the states before kFirstActiveState
  // (the position p_x, p_y).
  static constexpr int kJacobianRows = 2;
  static constexpr int kFirstActiveState = 2;
  static constexpr bool kHasSteering = false;
  static constexpr int kSteeringIndex = -1;
  static constexpr const char* kName = "unicycle4";
  using State = Eigen::Matrix<Scalar, kStates, 1>;
  using Control = Eigen::Matrix<Scalar, kControls, 1>;
  using StateJacobian = Eigen::Matrix<Scalar, kStates, kStates>;
  using ControlJacobian = Eigen::Matrix<Scalar, kStates, kControls>;

  bool valid() const { return true; }

  struct Partials {
    Scalar v, sin_theta, cos_theta;
  };

  State derivative(const State& x, const Control& u, Partials* p = nullptr) const {
    using std::cos;
    using std::sin;
    const Scalar s = sin(x(2)), c = cos(x(2));
    if (p) *p = Partials{x(3), s, c};
    State dx;
    dx << x(3) * s, x(3) * c, u(0), u(1);
    return dx;
  }

  // f_x M for any M with kStates rows (4 non-zeros in f_x).
  // The result keeps M's storage order (row-major M: contiguous rows).
  template <typename Derived>
  typename Derived::PlainObject times_jacobian(const Partials& p,
                                               const Eigen::MatrixBase<Derived>& M) const {
    typename Derived::PlainObject out;
    out.row(0) = (p.v * p.cos_theta) * M.row(2) + p.sin_theta * M.row(3);
    out.row(1) = (-p.v * p.sin_theta) * M.row(2) + p.cos_theta * M.row(3);
    out.row(2).setZero();
    out.row(3).setZero();
    return out;
  }

  void jacobian(const State& x, StateJacobian& fx) const {
    using std::cos;
    using std::sin;
    fx.setZero();
    fx(0, 2) = x(3) * cos(x(2));
    fx(0, 3) = sin(x(2));
    fx(1, 2) = -x(3) * sin(x(2));
    fx(1, 3) = cos(x(2));
  }

  static ControlJacobian control_jacobian() {
    ControlJacobian fu = ControlJacobian::Zero();
    fu(2, 0) = Scalar(1);
    fu(3, 1) = Scalar(1);
    return fu;
  }

  // Its inputs are the turn rate and acceleration themselves: with u = 0 it
  // already keeps its heading and speed, so nothing needs settling.
  using Gain = Eigen::Matrix<Scalar, kControls, kStates>;
  static Gain settling_gain(Scalar) { return Gain::Zero(); }
};

}  // namespace vigil::planner
