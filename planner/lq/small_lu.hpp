#pragma once
// S X = Y for a small fixed-size square S by LU with partial pivoting, in
// plain loops. Eigen's PartialPivLU solve runs its blocked triangular
// kernels, which are slower at m <= 12 and keep a heap fallback that the
// bare-metal image's nm gate would flag.
#include <Eigen/Core>
#include <cmath>

namespace vigil::planner {

// Factorises S in place and overwrites Y with X. Returns the ratio of the
// smallest to the largest pivot magnitude (0 when S is singular), a cheap
// conditioning signal.
template <typename Scalar, int M, int C>
Scalar lu_solve_in_place(Eigen::Matrix<Scalar, M, M>& S, Eigen::Matrix<Scalar, M, C>& Y) {
  using std::abs;
  Scalar pivot_min = Scalar(0), pivot_max = Scalar(0);
  for (int k = 0; k < M; ++k) {
    int p = k;
    for (int i = k + 1; i < M; ++i)
      if (abs(S(i, k)) > abs(S(p, k))) p = i;
    if (p != k) {
      S.row(k).swap(S.row(p));
      Y.row(k).swap(Y.row(p));
    }
    const Scalar pivot = S(k, k);
    const Scalar mag = abs(pivot);
    if (!(mag > Scalar(0))) return Scalar(0);
    pivot_min = k == 0 ? mag : (mag < pivot_min ? mag : pivot_min);
    pivot_max = mag > pivot_max ? mag : pivot_max;
    for (int i = k + 1; i < M; ++i) {
      const Scalar f = S(i, k) / pivot;
      S(i, k) = f;
      for (int j = k + 1; j < M; ++j) S(i, j) -= f * S(k, j);
      for (int j = 0; j < C; ++j) Y(i, j) -= f * Y(k, j);
    }
  }
  for (int k = M - 1; k >= 0; --k) {
    for (int i = k + 1; i < M; ++i)
      for (int j = 0; j < C; ++j) Y(k, j) -= S(k, i) * Y(i, j);
    const Scalar inv = Scalar(1) / S(k, k);
    for (int j = 0; j < C; ++j) Y(k, j) *= inv;
  }
  return pivot_min / pivot_max;
}

}  // namespace vigil::planner
