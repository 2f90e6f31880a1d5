#pragma once
// Every cost term of math.md §3 is 1/2 w r(x)^2 for one or two scalar
// residuals r with a sparse gradient. The Hessian used is the Gauss-Newton
// form w (grad r)(grad r)^T; it is exact for every term whose residual is
// affine where it is active (lane centre, speed, state references,
// adversarial), and drops the negative semidefinite curvature of the
// proximity hinge.
#include <array>

namespace vigil::planner {

template <typename Scalar>
struct Residual {
  static constexpr int kMaxEntries = 4;
  Scalar value = Scalar(0);
  int count = 0;                           // non-zero gradient entries
  std::array<int, kMaxEntries> index{};    // into the joint state
  std::array<Scalar, kMaxEntries> grad{};  // d r / d x at those entries

  void add(int i, Scalar g) {
    index[count] = i;
    grad[count] = g;
    ++count;
  }
};

template <typename Scalar>
struct ResidualPair {
  std::array<Residual<Scalar>, 2> r{};
  int count = 0;
  Residual<Scalar>& next() {
    r[count] = Residual<Scalar>{};
    return r[count++];
  }
};

// Adds 1/2 w r^2 to value, its gradient to l and its Gauss-Newton Hessian to Q.
template <typename Scalar, typename Vec, typename Mat>
void accumulate(const Residual<Scalar>& res, Scalar w, Scalar& value, Vec* l, Mat* Q) {
  value += Scalar(0.5) * w * res.value * res.value;
  if (l != nullptr)
    for (int a = 0; a < res.count; ++a) (*l)(res.index[a]) += w * res.value * res.grad[a];
  if (Q != nullptr)
    for (int a = 0; a < res.count; ++a)
      for (int b = 0; b < res.count; ++b)
        (*Q)(res.index[a], res.index[b]) += w * res.grad[a] * res.grad[b];
}

}  // namespace vigil::planner
