#pragma once
// Central finite differences and a matrix comparison that names the worst
// entry, shared by the unit tests. Fixed-size Eigen only: the planner target
// defines EIGEN_NO_MALLOC, so a dynamic matrix would assert in debug builds.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace vigil::test {

// Default step: the central difference's truncation error is h^2 f'''/6 and
// its round-off eps |f| / h; h = 1e-6 keeps both near 1e-10 for O(1)..O(10) data.
inline constexpr double kStep = 1e-6;

// J(:, j) = (f(x + h e_j) - f(x - h e_j)) / 2h for a vector-valued f.
template <int Rows, int Cols, typename F>
Eigen::Matrix<double, Rows, Cols> central_jacobian(F&& f, const Eigen::Matrix<double, Cols, 1>& x,
                                                   double h = kStep) {
  Eigen::Matrix<double, Rows, Cols> J;
  for (int j = 0; j < Cols; ++j) {
    Eigen::Matrix<double, Cols, 1> xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    J.col(j) = (f(xp) - f(xm)) / (2 * h);
  }
  return J;
}

// Gradient of a scalar f.
template <int Dim, typename F>
Eigen::Matrix<double, Dim, 1> central_gradient(F&& f, const Eigen::Matrix<double, Dim, 1>& x,
                                               double h = kStep) {
  Eigen::Matrix<double, Dim, 1> g;
  for (int j = 0; j < Dim; ++j) {
    Eigen::Matrix<double, Dim, 1> xp = x, xm = x;
    xp(j) += h;
    xm(j) -= h;
    g(j) = (f(xp) - f(xm)) / (2 * h);
  }
  return g;
}

// Hessian of a scalar f by second central differences. Exact up to
// round-off (eps |f| / h^2) when f is quadratic within h of x, which is
// where the tests use it; hence a larger default step.
template <int Dim, typename F>
Eigen::Matrix<double, Dim, Dim> central_hessian(F&& f, const Eigen::Matrix<double, Dim, 1>& x,
                                                double h = 1e-3) {
  Eigen::Matrix<double, Dim, Dim> H;
  for (int a = 0; a < Dim; ++a)
    for (int b = 0; b < Dim; ++b) {
      auto at = [&](double sa, double sb) {
        Eigen::Matrix<double, Dim, 1> y = x;
        y(a) += sa * h;
        y(b) += sb * h;
        return f(y);
      };
      H(a, b) = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4 * h * h);
    }
  return H;
}

// |actual - expected| <= tol * max(1, |expected|) entry by entry.
template <typename A, typename B>
::testing::AssertionResult matrices_near(const Eigen::MatrixBase<A>& actual,
                                         const Eigen::MatrixBase<B>& expected, double tol) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols())
    return ::testing::AssertionFailure() << "shape mismatch";
  double worst = 0;
  int wr = -1, wc = -1;
  for (int r = 0; r < actual.rows(); ++r)
    for (int c = 0; c < actual.cols(); ++c) {
      const double e = expected(r, c);
      const double err = std::abs(actual(r, c) - e) / std::max(1.0, std::abs(e));
      if (!(err <= worst) || !std::isfinite(actual(r, c))) {
        worst = std::isfinite(err) ? err : INFINITY;
        wr = r;
        wc = c;
      }
    }
  if (worst <= tol) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os << "worst scaled error " << worst << " > " << tol << " at (" << wr << ", " << wc
     << "): actual " << actual(wr, wc) << ", expected " << expected(wr, wc) << "\nactual:\n"
     << actual << "\nexpected:\n"
     << expected;
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace vigil::test
