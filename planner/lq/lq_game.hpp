#pragma once
// One step of an LQ game on the joint state with the block structure of
// decoupled players: A = blkdiag(A_1..A_N), B_i non-zero only in player i's
// rows (b_i), and each player's input cost on its own input only (R_ij = 0
// for i != j, R_ii diagonal): what every cost term of math.md §3 gives.
#include <Eigen/Core>
#include <array>

namespace vigil::planner {

template <typename P>
struct LinearModel {
  typename P::StateBlocks A;    // A_i, n_i x n_i
  typename P::ControlBlocks B;  // b_i, n_i x m_i
};

// Each player's quadratic model of its cost at one step.
template <typename P>
struct QuadraticModel {
  using Scalar = typename P::Scalar;
  static constexpr int N = P::N, n = P::n, m = P::m;
  std::array<Eigen::Matrix<Scalar, n, n>, N> Q;  // d2 g_i / dx2 (with regularisation)
  std::array<Eigen::Matrix<Scalar, n, 1>, N> l;  // d g_i / dx
  Eigen::Matrix<Scalar, m, 1> R;                 // diag of R_ii, joint order (with regularisation)
  Eigen::Matrix<Scalar, m, 1> r;                 // d g_i / du_i, joint order
  std::array<Scalar, N> value;                   // g_i including penalty terms
  // The players whose blocks some term of Q couples (bit i for player i), as
  // the model's builder recorded them while adding the terms; kUnknown when
  // it did not, and the LQ step then reads them off Q.
  static constexpr unsigned kUnknown = ~0u;
  unsigned coupling = kUnknown;

  void set_zero() {
    coupling = kUnknown;
    for (int i = 0; i < N; ++i) {
      Q[i].setZero();
      l[i].setZero();
      value[i] = Scalar(0);
    }
    R.setZero();
    r.setZero();
  }
};

// Value function of every player at one step: V_i(dx) = 1/2 dx'Z_i dx + zeta_i'dx.
template <typename P>
struct ValueFunctions {
  using Scalar = typename P::Scalar;
  std::array<Eigen::Matrix<Scalar, P::n, P::n>, P::N> Z;
  std::array<Eigen::Matrix<Scalar, P::n, 1>, P::N> zeta;
};

template <typename P>
using Gain = Eigen::Matrix<typename P::Scalar, P::m, P::n>;

template <typename P>
struct LqStepResult {
  bool regularised = false;  // S was near-singular and got a diagonal shift
  // The players solved as one game, bit i for player i: all of them on the
  // coupled step, none when player by player, a group in between.
  unsigned joint = 0;
};

}  // namespace vigil::planner
