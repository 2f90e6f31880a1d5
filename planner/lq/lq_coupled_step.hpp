#pragma once
// The LQ feedback Nash step of math.md §6.4 (Basar & Olsder, Cor. 6.1) on
// the joint state: every player's value function at k+1 in, the strategies
// u_i = -P_i dx - alpha_i and the value functions at k out. The general
// case; lq_feedback_nash_step uses it where cheaper forms do not apply.
#include <Eigen/Core>
#include <limits>
#include <tuple>

#include "planner/core/static_for.hpp"
#include "planner/lq/column_product.hpp"
#include "planner/lq/lq_game.hpp"
#include "planner/lq/small_lu.hpp"

namespace vigil::planner {

// The closed loop under the strategies u = -P dx - alpha:
// F = A - sum_j B_j P_j and beta = -sum_j B_j alpha_j, row block by row block.
template <typename P>
void closed_loop(const LinearModel<P>& lin, const Gain<P>& gain,
                 const Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha,
                 Eigen::Matrix<typename P::Scalar, P::n, P::n>& F,
                 Eigen::Matrix<typename P::Scalar, P::n, 1>& beta) {
  static_for<P::N>([&](auto J) {
    constexpr int j = J, oj = P::state_offset[j], cj = P::control_offset[j];
    constexpr int nj = P::state_dim[j], mj = P::control_dim[j];
    const auto& bj = std::get<j>(lin.B);
    F.template middleRows<nj>(oj) = -bj.lazyProduct(gain.template middleRows<mj>(cj));
    F.template block<nj, nj>(oj, oj) += std::get<j>(lin.A);
    beta.template segment<nj>(oj) = -bj.lazyProduct(alpha.template segment<mj>(cj));
  });
}

// The recursion on the joint state, for steps where some term couples
// players. F and beta: the closed loop it builds, for a caller that needs
// it too (lq_grouped_step).
template <typename P>
LqStepResult<P> lq_coupled_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                                ValueFunctions<P>& V /* in: k+1, out: k */, Gain<P>& gain,
                                Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha,
                                Eigen::Matrix<typename P::Scalar, P::n, P::n>& F,
                                Eigen::Matrix<typename P::Scalar, P::n, 1>& beta) {
  using Scalar = typename P::Scalar;
  constexpr int n = P::n, m = P::m, N = P::N;
  Eigen::Matrix<Scalar, m, m> S;
  Eigen::Matrix<Scalar, m, n + 1> Y;

  // S_ij = b_i' Z_i[i,j] b_j + delta_ij R_ii;  Y_i = [b_i' Z_i[i,:] A | b_i' zeta_i[i] + r_i]
  static_for<N>([&](auto I) {
    constexpr int i = I, oi = P::state_offset[i], ci = P::control_offset[i];
    constexpr int ni = P::state_dim[i], mi = P::control_dim[i];
    const auto& bi = std::get<i>(lin.B);
    const Eigen::Matrix<Scalar, mi, n> btZ =
        bi.transpose().lazyProduct(V.Z[i].template middleRows<ni>(oi));
    static_for<N>([&](auto J) {
      constexpr int j = J, oj = P::state_offset[j], cj = P::control_offset[j];
      constexpr int nj = P::state_dim[j], mj = P::control_dim[j];
      S.template block<mi, mj>(ci, cj) =
          btZ.template middleCols<nj>(oj).lazyProduct(std::get<j>(lin.B));
      Y.template block<mi, nj>(ci, oj) =
          btZ.template middleCols<nj>(oj).lazyProduct(std::get<j>(lin.A));
    });
    S.template block<mi, mi>(ci, ci).diagonal() += quad.R.template segment<mi>(ci);
    Y.template block<mi, 1>(ci, n) =
        bi.transpose().lazyProduct(V.zeta[i].template segment<ni>(oi)) +
        quad.r.template segment<mi>(ci);
  });

  LqStepResult<P> result;
  result.joint = (1u << N) - 1;
  // S is not symmetric; a tiny pivot means some player's best response is
  // ill-posed at this step. Shift and count rather than divide by ~0.
  Eigen::Matrix<Scalar, m, m> LU = S;
  Eigen::Matrix<Scalar, m, n + 1> X = Y;
  if (!(lu_solve_in_place(LU, X) > kIllPosedPivotRatio<Scalar>)) {
    const Scalar shift = Scalar(1e-6) * (Scalar(1) + S.diagonal().cwiseAbs().maxCoeff());
    S.diagonal().array() += shift;
    X = Y;
    // Still singular (or not finite): no strategy solves this step. NaN
    // gains make the sweep non-finite, so the solve says `diverged` and
    // falls back to its best iterate instead of running on B'ZA unsolved.
    if (!(lu_solve_in_place(S, X) > Scalar(0)))
      X.setConstant(std::numeric_limits<Scalar>::quiet_NaN());
    result.regularised = true;
  }
  gain = X.template leftCols<n>();
  alpha = X.col(n);

  closed_loop(lin, gain, alpha, F, beta);

  // zeta_i = F'(zeta_i' + Z_i' beta) + l_i + P_i'(R_ii alpha_i - r_i)
  // Z_i    = F' Z_i' F + Q_i + P_i' R_ii P_i
  // One call per player, never inlined: inlined, its ~3 KiB frame (the
  // M7's largest) would stack on the next player's (13.6 KiB measured
  // instead of 10.4 KiB).
  static_for<N>([&](auto I) __attribute__((noinline)) {
    constexpr int i = I, ci = P::control_offset[i], mi = P::control_dim[i];
    const auto Pi = gain.template middleRows<mi>(ci);
    const auto Ri = quad.R.template segment<mi>(ci);
    const Eigen::Matrix<Scalar, n, 1> carried = V.zeta[i] + V.Z[i].lazyProduct(beta);
    const Eigen::Matrix<Scalar, mi, 1> own =
        Ri.cwiseProduct(alpha.template segment<mi>(ci)) - quad.r.template segment<mi>(ci);
    V.zeta[i] = F.transpose().lazyProduct(carried) + quad.l[i] + Pi.transpose().lazyProduct(own);
    // F' Z' F + P_i' R_ii P_i = H' G with H = [F; P_i], G = [Z' F; R_ii P_i]:
    // one product, and only its upper triangle (Z is symmetric), mirrored so
    // round-off cannot make Z drift from symmetry over K steps. Each entry
    // is a dot product of two contiguous columns, H(:, r) . G(:, c): the
    // same sum, in the same order, as the triangular lazyProduct this
    // replaced, whose per-entry loop overhead cost ~15 % more instructions.
    Eigen::Matrix<Scalar, n + mi, n> H, G;
    H.template topRows<n>() = F;
    H.template bottomRows<mi>() = Pi;
    column_product(V.Z[i], F, G.template topRows<n>());
    G.template bottomRows<mi>() = Ri.asDiagonal() * Pi;
    // Z_i' is not read past G, so Z_i is built in its place.
    V.Z[i] = quad.Q[i];
    for (int c = 0; c < n; ++c)
      for (int r = 0; r <= c; ++r) {
        V.Z[i](r, c) += H.col(r).cwiseProduct(G.col(c)).sum();
        V.Z[i](c, r) = V.Z[i](r, c);
      }
  });
  return result;
}

template <typename P>
LqStepResult<P> lq_coupled_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                                ValueFunctions<P>& V /* in: k+1, out: k */, Gain<P>& gain,
                                Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
  Eigen::Matrix<typename P::Scalar, P::n, P::n> F;
  Eigen::Matrix<typename P::Scalar, P::n, 1> beta;
  return lq_coupled_step(lin, quad, V, gain, alpha, F, beta);
}

}  // namespace vigil::planner
