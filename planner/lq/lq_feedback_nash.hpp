#pragma once
// The LQ feedback Nash step of math.md §6.4 (Basar & Olsder, Cor. 6.1) on
// fixed-size blocks. Given every player's value function at k+1 it returns
// the strategies u_i = -P_i dx - alpha_i at k and the value functions at k.
#include <Eigen/Core>
#include <tuple>

#include "planner/core/static_for.hpp"
#include "planner/lq/column_product.hpp"
#include "planner/lq/lq_game.hpp"
#include "planner/lq/small_lu.hpp"

namespace vigil::planner {

template <typename P>
struct LqStepResult {
  bool regularised = false;  // S was near-singular and got a diagonal shift
  bool decoupled = false;    // solved player by player (lq_decoupled_step)
};

// Whether M (n x n) is exactly zero outside the players' diagonal blocks.
template <typename P, typename Mat>
bool is_block_diagonal(const Mat& M) {
  using Scalar = typename P::Scalar;
  bool zero = true;
  static_for<P::N>([&](auto I) {
    constexpr int oi = P::state_offset[I], ni = P::state_dim[I], after = P::n - oi - ni;
    if constexpr (oi > 0)
      zero = zero && (M.template block<ni, oi>(oi, 0).array() == Scalar(0)).all();
    if constexpr (after > 0)
      zero = zero && (M.template block<ni, after>(oi, oi + ni).array() == Scalar(0)).all();
  });
  return zero;
}

// Player i's value function on block j, from the block-diagonal strategy:
// F_j = A_j - b_j P_jj, beta_j = -b_j alpha_j,
//   zeta_i[j] = F_j'(zeta_i[j] + Z_i[j,j] beta_j) + l_i[j] (+ P_ii'(R_ii alpha_i - r_i), j = i)
//   Z_i[j,j]  = F_j' Z_i[j,j] F_j + Q_i[j,j]                (+ P_ii' R_ii P_ii, j = i)
template <typename P, int i, int j>
void decoupled_block_update(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                            ValueFunctions<P>& V, const Gain<P>& gain,
                            const Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
  using Scalar = typename P::Scalar;
  constexpr int oj = P::state_offset[j], cj = P::control_offset[j];
  constexpr int nj = P::state_dim[j], mj = P::control_dim[j];
  const auto& bj = std::get<j>(lin.B);
  const auto Pj = gain.template block<mj, nj>(cj, oj);
  const Eigen::Matrix<Scalar, nj, nj> F = std::get<j>(lin.A) - bj.lazyProduct(Pj);
  const Eigen::Matrix<Scalar, nj, 1> beta = -bj.lazyProduct(alpha.template segment<mj>(cj));
  auto Z = V.Z[i].template block<nj, nj>(oj, oj);
  auto zeta = V.zeta[i].template segment<nj>(oj);
  const Eigen::Matrix<Scalar, nj, 1> carried = zeta + Z.lazyProduct(beta);
  Eigen::Matrix<Scalar, nj, 1> zeta_k =
      F.transpose().lazyProduct(carried) + quad.l[i].template segment<nj>(oj);
  const Eigen::Matrix<Scalar, nj, nj> ZF = Z.lazyProduct(F);
  Eigen::Matrix<Scalar, nj, nj> Z_k =
      F.transpose().lazyProduct(ZF) + quad.Q[i].template block<nj, nj>(oj, oj);
  if constexpr (j == i) {
    const auto Ri = quad.R.template segment<mj>(cj);
    const Eigen::Matrix<Scalar, mj, 1> own =
        Ri.cwiseProduct(alpha.template segment<mj>(cj)) - quad.r.template segment<mj>(cj);
    zeta_k += Pj.transpose().lazyProduct(own);
    const Eigen::Matrix<Scalar, mj, nj> RP = Ri.asDiagonal() * Pj;
    Z_k += Pj.transpose().lazyProduct(RP);
  }
  zeta = zeta_k;
  for (int c = 0; c < nj; ++c)  // the upper triangle, mirrored, as the coupled step
    for (int r = 0; r <= c; ++r) Z(r, c) = Z(c, r) = Z_k(r, c);
}

// The step where no cost term couples two players, at this step or any
// later one: every Q_i and every Z_i' is block diagonal. Then S, P and F
// are block diagonal, each Z_i stays so, and every block is its own small
// problem: about N sum_j n_j^3 work instead of N n^3 (3 k flops against
// 49 k in the intersection, whose last ~80 steps are like this once the
// players have parted). The result equals the coupled step's up to
// rounding (test LqFeedbackNash.DecoupledStepMatchesTheCoupledOne); the
// conditioning check is per player. False, with nothing written to V,
// when a player's S_ii is near-singular: the coupled step then regularises.
template <typename P>
bool lq_decoupled_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                       ValueFunctions<P>& V, Gain<P>& gain,
                       Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
  using Scalar = typename P::Scalar;
  constexpr int N = P::N;
  bool well_posed = true;
  gain.setZero();
  static_for<N>([&](auto I) {
    constexpr int i = I, oi = P::state_offset[i], ci = P::control_offset[i];
    constexpr int ni = P::state_dim[i], mi = P::control_dim[i];
    const auto& bi = std::get<i>(lin.B);
    const Eigen::Matrix<Scalar, mi, ni> btZ =
        bi.transpose().lazyProduct(V.Z[i].template block<ni, ni>(oi, oi));
    Eigen::Matrix<Scalar, mi, mi> S = btZ.lazyProduct(bi);
    S.diagonal() += quad.R.template segment<mi>(ci);
    Eigen::Matrix<Scalar, mi, ni + 1> X;
    X.template leftCols<ni>() = btZ.lazyProduct(std::get<i>(lin.A));
    X.col(ni) = bi.transpose().lazyProduct(V.zeta[i].template segment<ni>(oi)) +
                quad.r.template segment<mi>(ci);
    if (!(lu_solve_in_place(S, X) > Scalar(1e-12))) well_posed = false;
    gain.template block<mi, ni>(ci, oi) = X.template leftCols<ni>();
    alpha.template segment<mi>(ci) = X.col(ni);
  });
  if (!well_posed) return false;

  static_for<N>([&](auto I) {
    static_for<N>([&](auto J) { decoupled_block_update<P, I, J>(lin, quad, V, gain, alpha); });
  });
  return true;
}

template <typename P>
LqStepResult<P> lq_coupled_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                                ValueFunctions<P>& V, Gain<P>& gain,
                                Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha);

// One step backward: player by player where nothing couples them any more,
// the coupled recursion elsewhere.
template <typename P>
LqStepResult<P> lq_feedback_nash_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                                      ValueFunctions<P>& V /* in: k+1, out: k */, Gain<P>& gain,
                                      Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
  bool decoupled = true;
  for (int i = 0; i < P::N && decoupled; ++i)
    decoupled = is_block_diagonal<P>(quad.Q[i]) && is_block_diagonal<P>(V.Z[i]);
  if (decoupled && lq_decoupled_step(lin, quad, V, gain, alpha)) {
    LqStepResult<P> r;
    r.decoupled = true;
    return r;
  }
  return lq_coupled_step(lin, quad, V, gain, alpha);
}

// The recursion on the joint state, for steps where some term couples players.
template <typename P>
LqStepResult<P> lq_coupled_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                                ValueFunctions<P>& V /* in: k+1, out: k */, Gain<P>& gain,
                                Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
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
  // S is not symmetric; a tiny pivot means some player's best response is
  // ill-posed at this step. Shift and count rather than divide by ~0.
  Eigen::Matrix<Scalar, m, m> LU = S;
  Eigen::Matrix<Scalar, m, n + 1> X = Y;
  if (!(lu_solve_in_place(LU, X) > Scalar(1e-12))) {
    const Scalar shift = Scalar(1e-6) * (Scalar(1) + S.diagonal().cwiseAbs().maxCoeff());
    S.diagonal().array() += shift;
    X = Y;
    lu_solve_in_place(S, X);
    result.regularised = true;
  }
  gain = X.template leftCols<n>();
  alpha = X.col(n);

  // F = A - sum_j B_j P_j and beta = -sum_j B_j alpha_j, row block by row block.
  Eigen::Matrix<Scalar, n, n> F;
  Eigen::Matrix<Scalar, n, 1> beta;
  static_for<N>([&](auto J) {
    constexpr int j = J, oj = P::state_offset[j], cj = P::control_offset[j];
    constexpr int nj = P::state_dim[j], mj = P::control_dim[j];
    const auto& bj = std::get<j>(lin.B);
    F.template middleRows<nj>(oj) = -bj.lazyProduct(gain.template middleRows<mj>(cj));
    F.template block<nj, nj>(oj, oj) += std::get<j>(lin.A);
    beta.template segment<nj>(oj) = -bj.lazyProduct(alpha.template segment<mj>(cj));
  });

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

// The feedback first-order conditions along a trajectory with strategies
// fixed (math.md §6.5): with lambda_i = dJ_i/dx_k under everyone's feedback,
//   grad_i,k  = r_i + b_i' lambda_i,k+1[i]               (zero at a feedback Nash point)
//   lambda_i,k = l_i + (A - sum_{j != i} B_j P_j)' lambda_i,k+1.
// Returns sum_i |grad_i,k|^2 and steps `lambda` from k+1 to k.
template <typename P>
typename P::Scalar feedback_gradient_step(
    const LinearModel<P>& lin, const QuadraticModel<P>& quad, const Gain<P>& gain,
    std::array<Eigen::Matrix<typename P::Scalar, P::n, 1>, P::N>& lambda) {
  using Scalar = typename P::Scalar;
  constexpr int n = P::n, m = P::m, N = P::N;
  Scalar sq = Scalar(0);
  static_for<N>([&](auto I) {
    constexpr int i = I;
    // bt_lambda_j = b_j' lambda_i[j] for every j: the control-space sensitivity.
    Eigen::Matrix<Scalar, m, 1> bt_lambda;
    Eigen::Matrix<Scalar, n, 1> next = quad.l[i];
    static_for<N>([&](auto J) {
      constexpr int j = J, oj = P::state_offset[j], cj = P::control_offset[j];
      constexpr int nj = P::state_dim[j], mj = P::control_dim[j];
      const auto lam_j = lambda[i].template segment<nj>(oj);
      bt_lambda.template segment<mj>(cj) = std::get<j>(lin.B).transpose().lazyProduct(lam_j);
      next.template segment<nj>(oj) += std::get<j>(lin.A).transpose().lazyProduct(lam_j);
    });
    constexpr int ci = P::control_offset[i], mi = P::control_dim[i];
    const Eigen::Matrix<Scalar, mi, 1> g =
        quad.r.template segment<mi>(ci) + bt_lambda.template segment<mi>(ci);
    sq += g.squaredNorm();
    // Others' feedback: - sum_{j != i} P_j' b_j' lambda_i[j]
    bt_lambda.template segment<mi>(ci).setZero();
    next.noalias() -= gain.transpose().lazyProduct(bt_lambda);
    lambda[i] = next;
  });
  return sq;
}

}  // namespace vigil::planner
