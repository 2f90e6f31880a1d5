#pragma once
// S X = Y for a small fixed-size square S by LU with partial pivoting, in
// plain loops. Eigen's PartialPivLU solve runs its blocked triangular
// kernels, which are slower at m <= 12 and keep a heap fallback that the
// bare-metal image's nm gate would flag.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/core/static_for.hpp"

namespace vigil::planner {

// Below this ratio of the smallest to the largest pivot an LQ step's S is
// treated as singular: 1e-12 in double; in float, where 1e-12 is never
// reached before an exact zero, a hundred epsilons.
template <typename Scalar>
constexpr Scalar kIllPosedPivotRatio = std::max(Scalar(1e-12),
                                                Scalar(100) *
                                                    std::numeric_limits<Scalar>::epsilon());

// Factorises S in place and overwrites Y with X. Returns the ratio of the
// smallest to the largest pivot magnitude (0 when S is singular, Y then
// unchanged), a cheap conditioning signal.
//
// S is factorised first (its rows swapped along, so the row permutation is
// known), then each column of Y, permuted, goes through the eliminations
// and the back substitution in a local vector: M values that can stay in
// registers, where updating whole rows of a column-major Y went through
// memory with stride M for every term. Every element sees the same
// operations in the same order as when Y's rows were swapped and
// eliminated along with S's.
template <typename Scalar, int M, int C>
Scalar lu_solve_in_place(Eigen::Matrix<Scalar, M, M>& S, Eigen::Matrix<Scalar, M, C>& Y) {
  using std::abs;
  Scalar pivot_min = Scalar(0), pivot_max = Scalar(0);
  int perm[M];  // row i of the factorised S is row perm[i] of the given one
  for (int i = 0; i < M; ++i) perm[i] = i;
  for (int k = 0; k < M; ++k) {
    int p = k;
    for (int i = k + 1; i < M; ++i)
      if (abs(S(i, k)) > abs(S(p, k))) p = i;
    if (p != k) {
      S.row(k).swap(S.row(p));
      std::swap(perm[k], perm[p]);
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
    }
  }
  Scalar inv[M];
  for (int k = 0; k < M; ++k) inv[k] = Scalar(1) / S(k, k);
  for (int j = 0; j < C; ++j) {
    Eigen::Matrix<Scalar, M, 1> y;
    for (int i = 0; i < M; ++i) y(i) = Y(perm[i], j);
    // Unrolled at compile time, so that y is M registers and not memory.
    static_for<M>([&](auto K) {
      constexpr int k = K;
      static_for<M>([&](auto I) {
        constexpr int i = I;
        if constexpr (i > k) y(i) -= S(i, k) * y(k);
      });
    });
    static_for<M>([&](auto R) {
      constexpr int k = M - 1 - int(R);
      static_for<M>([&](auto I) {
        constexpr int i = I;
        if constexpr (i > k) y(k) -= S(k, i) * y(i);
      });
      y(k) *= inv[k];
    });
    Y.col(j) = y;
  }
  return pivot_min / pivot_max;
}

}  // namespace vigil::planner
