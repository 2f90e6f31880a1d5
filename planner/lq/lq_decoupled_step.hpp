#pragma once
// The LQ feedback Nash step where no cost term couples two players, at this
// step or any later one: every block is its own small problem.
#include <Eigen/Core>
#include <array>
#include <tuple>

#include "planner/core/static_for.hpp"
#include "planner/lq/column_product.hpp"
#include "planner/lq/lq_game.hpp"
#include "planner/lq/small_lu.hpp"

namespace vigil::planner {

// The players that M (n x n) couples, added to `joint`: bits a and b set
// when block (a, b) or (b, a) holds a non-zero entry, a != b. A pair whose
// players are both in `joint` already is not looked at.
template <typename P, typename Mat>
unsigned coupled_players(const Mat& M, unsigned joint = 0) {
  using Scalar = typename P::Scalar;
  static_for<P::N>([&](auto A) {
    static_for<P::N>([&](auto B) {
      constexpr int a = A, b = B;
      constexpr unsigned pair = (1u << a) | (1u << b);
      if constexpr (a < b) {
        constexpr int oa = P::state_offset[a], na = P::state_dim[a];
        constexpr int ob = P::state_offset[b], nb = P::state_dim[b];
        if ((joint & pair) != pair &&
            (!(M.template block<na, nb>(oa, ob).array() == Scalar(0)).all() ||
             !(M.template block<nb, na>(ob, oa).array() == Scalar(0)).all()))
          joint |= pair;
      }
    });
  });
  return joint;
}

// The players that some cost term at this step, or some later one, couples:
// the union over every Q_i and every Z_i'. Zero when all are block diagonal.
// Q's coupling is the one quadraticise recorded, when it did: scanning the
// off-diagonal blocks of every Q_i cost 3 % of an intersection solve.
// z_joint bounds the players the Z_i' couple (the last step's joint: every
// form of the step leaves Z_i block diagonal outside it); when it is all of
// them, the bound says nothing and the Z_i' are looked at.
template <typename P>
unsigned coupled_players(const QuadraticModel<P>& quad, const ValueFunctions<P>& V,
                         unsigned z_joint) {
  constexpr unsigned all = (1u << P::N) - 1;
  const bool look_at_z = z_joint == all;
  const bool q_known = quad.coupling != QuadraticModel<P>::kUnknown;
  unsigned joint = (look_at_z ? 0 : z_joint) | (q_known ? quad.coupling : 0);
  for (int i = 0; i < P::N && joint != all; ++i) {
    if (!q_known) joint = coupled_players<P>(quad.Q[i], joint);
    if (look_at_z && joint != all) joint = coupled_players<P>(V.Z[i], joint);
  }
  return joint;
}

// A value carried back through a closed loop (F, beta) on states where its
// owner's own strategy does not act (another player's block, or a group's
// states for a player outside it):
//   zeta <- F'(zeta + Z beta) + l,   Z <- F' Z F + Q
// with Z's upper triangle formed and mirrored, as the coupled step does.
// Z and zeta may be blocks of a larger matrix.
template <typename Fm, typename Bv, typename Qm, typename Lv, typename Zm, typename Zv>
void carry_value(const Fm& F, const Bv& beta, const Qm& Q, const Lv& l,
                 const Eigen::MatrixBase<Zm>& Z_, const Eigen::MatrixBase<Zv>& zeta_) {
  using Scalar = typename Zm::Scalar;
  constexpr int n = Zm::RowsAtCompileTime;
  // Eigen's idiom for writing through an expression (a block) passed by const ref.
  auto& Z = const_cast<Eigen::MatrixBase<Zm>&>(Z_);
  auto& zeta = const_cast<Eigen::MatrixBase<Zv>&>(zeta_);
  const Eigen::Matrix<Scalar, n, 1> carried = zeta + Z.lazyProduct(beta);
  zeta = F.transpose().lazyProduct(carried) + l;
  Eigen::Matrix<Scalar, n, n> ZF =
      Eigen::Matrix<Scalar, n, n>::Zero();  // GCC 12 cannot see column_product fill it
  column_product(Z, F, ZF);
  for (int c = 0; c < n; ++c)
    for (int r = 0; r <= c; ++r) Z(r, c) = Z(c, r) = Q(r, c) + F.col(r).dot(ZF.col(c));
}

// Player i's value function on block j, from the block-diagonal strategy's
// closed loop there, F_j = A_j - b_j P_jj and beta_j = -b_j alpha_j:
//   zeta_i[j] = F_j'(zeta_i[j] + Z_i[j,j] beta_j) + l_i[j] (+ P_ii'(R_ii alpha_i - r_i), j = i)
//   Z_i[j,j]  = F_j' Z_i[j,j] F_j + Q_i[j,j]                (+ P_ii' R_ii P_ii, j = i)
template <typename P, int i, int j, typename Fj, typename Bj>
void decoupled_block_update(const QuadraticModel<P>& quad, ValueFunctions<P>& V,
                            const Gain<P>& gain,
                            const Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha, const Fj& F,
                            const Bj& beta) {
  using Scalar = typename P::Scalar;
  constexpr int oj = P::state_offset[j], cj = P::control_offset[j];
  constexpr int nj = P::state_dim[j], mj = P::control_dim[j];
  auto Z = V.Z[i].template block<nj, nj>(oj, oj);
  auto zeta = V.zeta[i].template segment<nj>(oj);
  carry_value(F, beta, quad.Q[i].template block<nj, nj>(oj, oj), quad.l[i].template segment<nj>(oj),
              Z, zeta);
  if constexpr (j == i) {  // player i's own strategy acts on its own block
    const auto Pj = gain.template block<mj, nj>(cj, oj);
    const auto Ri = quad.R.template segment<mj>(cj);
    const Eigen::Matrix<Scalar, mj, 1> own =
        Ri.cwiseProduct(alpha.template segment<mj>(cj)) - quad.r.template segment<mj>(cj);
    zeta += Pj.transpose().lazyProduct(own);
    const Eigen::Matrix<Scalar, mj, nj> RP = Ri.asDiagonal() * Pj;
    for (int c = 0; c < nj; ++c)
      for (int r = 0; r <= c; ++r) Z(r, c) = Z(c, r) = Z(r, c) + Pj.col(r).dot(RP.col(c));
  }
}

// True when players a and b enter this step with the same value on block j
// and the same stage cost there, so that carrying it gives both the same bits.
template <typename P, int j>
bool same_block_value(const QuadraticModel<P>& quad, const ValueFunctions<P>& V, int a, int b) {
  constexpr int oj = P::state_offset[j], nj = P::state_dim[j];
  return quad.Q[a].template block<nj, nj>(oj, oj) == quad.Q[b].template block<nj, nj>(oj, oj) &&
         quad.l[a].template segment<nj>(oj) == quad.l[b].template segment<nj>(oj) &&
         V.Z[a].template block<nj, nj>(oj, oj) == V.Z[b].template block<nj, nj>(oj, oj) &&
         V.zeta[a].template segment<nj>(oj) == V.zeta[b].template segment<nj>(oj);
}

// Every player's value function on player j's block, where j's strategy
// acts on its own block only: j's closed loop there, once, then each value.
// Where no term couples j to the others, every other player sees j's block
// through the state regularisation alone, so their values there are the
// same numbers (from the horizon's end back to the last coupling term):
// such a value is carried once and copied: N - 2 of each block's N - 1
// outsider carries saved, bits unchanged.
template <typename P, int j>
void decoupled_block_values(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                            ValueFunctions<P>& V, const Gain<P>& gain,
                            const Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
  using Scalar = typename P::Scalar;
  constexpr int oj = P::state_offset[j], cj = P::control_offset[j];
  constexpr int nj = P::state_dim[j], mj = P::control_dim[j];
  const auto& bj = std::get<j>(lin.B);
  const Eigen::Matrix<Scalar, nj, nj> F =
      std::get<j>(lin.A) - bj.lazyProduct(gain.template block<mj, nj>(cj, oj));
  const Eigen::Matrix<Scalar, nj, 1> beta = -bj.lazyProduct(alpha.template segment<mj>(cj));
  // twin[i]: block j's first outsider, when i's value there equals its
  // value; else i. Only the first is compared with: in the tail, where
  // this pays, all the outsiders are alike.
  std::array<int, P::N> twin{};
  const int first = j == 0 ? 1 : 0;
  for (int i = 0; i < P::N; ++i)
    twin[i] = i != j && i > first && same_block_value<P, j>(quad, V, first, i) ? first : i;
  static_for<P::N>([&](auto I) {
    constexpr int i = I;
    if (twin[i] == i) {
      decoupled_block_update<P, i, j>(quad, V, gain, alpha, F, beta);
    } else {
      V.Z[i].template block<nj, nj>(oj, oj) = V.Z[twin[i]].template block<nj, nj>(oj, oj);
      V.zeta[i].template segment<nj>(oj) = V.zeta[twin[i]].template segment<nj>(oj);
    }
  });
}

// Player i's strategy when nothing couples it to another player: its own
// Riccati step on its block, u_i = -P_ii dx_i - alpha_i, written into its
// rows of gain and alpha. False when its S_ii is near-singular.
template <typename P, int i>
bool own_block_strategy(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                        const ValueFunctions<P>& V, Gain<P>& gain,
                        Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
  using Scalar = typename P::Scalar;
  constexpr int oi = P::state_offset[i], ci = P::control_offset[i];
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
  const bool well_posed = lu_solve_in_place(S, X) > kIllPosedPivotRatio<Scalar>;
  gain.template block<mi, ni>(ci, oi) = X.template leftCols<ni>();
  alpha.template segment<mi>(ci) = X.col(ni);
  return well_posed;
}

// The step where no cost term couples two players, at this step or any
// later one: every Q_i and every Z_i' is block diagonal. Then S, P and F
// are block diagonal, each Z_i stays so, and every block is its own small
// problem: about N sum_j n_j^3 work instead of N n^3 (10 k flops against
// 49 k in the intersection, whose last ~90 steps are like this once the
// players have parted). The result equals the coupled step's up to
// rounding (test LqFeedbackNash.DecoupledStepMatchesTheCoupledOne); the
// conditioning check is per player. False, with nothing written to V,
// when a player's S_ii is near-singular: the coupled step then regularises.
template <typename P>
bool lq_decoupled_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                       ValueFunctions<P>& V, Gain<P>& gain,
                       Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha) {
  constexpr int N = P::N;
  bool well_posed = true;
  gain.setZero();
  static_for<N>([&](auto I) {
    well_posed = own_block_strategy<P, I>(lin, quad, V, gain, alpha) && well_posed;
  });
  if (!well_posed) return false;

  static_for<N>([&](auto J) { decoupled_block_values<P, J>(lin, quad, V, gain, alpha); });
  return true;
}

}  // namespace vigil::planner
