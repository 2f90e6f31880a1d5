#pragma once
// The LQ feedback Nash step of math.md §6.4 (Basar & Olsder, Cor. 6.1) on
// fixed-size blocks. Given every player's value function at k+1 it returns
// the strategies u_i = -P_i dx - alpha_i at k and the value functions at k,
// on the cheapest form that the step's coupling allows.
#include <Eigen/Core>
#include <tuple>

#include "planner/core/static_for.hpp"
#include "planner/lq/lq_coupled_step.hpp"
#include "planner/lq/lq_decoupled_step.hpp"
#include "planner/lq/lq_game.hpp"
#include "planner/lq/lq_grouped_step.hpp"

namespace vigil::planner {

// Games of up to this many players get a grouped step for every group of
// two or more players short of all of them (4 for three players); each is
// a coupled step compiled at the group's size, so more players would
// multiply the code. Larger games use the coupled step whenever any two
// players are coupled.
constexpr int kMaxGroupedPlayers = 3;

// One step backward: player by player where nothing couples them any more,
// a group and its outsiders where only some are coupled, the coupled
// recursion elsewhere. z_joint: the players that the Z_i' may couple, the
// joint of the step at k+1 when a sweep passes it on; by default unknown,
// and then read off the Z_i'.
template <typename P>
LqStepResult<P> lq_feedback_nash_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                                      ValueFunctions<P>& V /* in: k+1, out: k */, Gain<P>& gain,
                                      Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha,
                                      unsigned z_joint = (1u << P::N) - 1) {
  constexpr int N = P::N;
  constexpr unsigned all = (1u << N) - 1;
  const unsigned joint = coupled_players(quad, V, z_joint);
  LqStepResult<P> result;
  if (joint == 0 && lq_decoupled_step(lin, quad, V, gain, alpha)) return result;
  if constexpr (N <= kMaxGroupedPlayers) {
    bool done = false;
    static_for<int(all)>([&](auto M) {
      constexpr unsigned mask = unsigned(int(M));
      if constexpr (count_players(mask) >= 2 && mask != all)
        if (joint == mask) done = lq_grouped_step<P, mask>(lin, quad, V, gain, alpha, result);
    });
    if (done) return result;
  }
  return lq_coupled_step(lin, quad, V, gain, alpha);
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
