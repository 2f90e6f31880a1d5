// The LQ feedback Nash step (math.md §6.4) against the definition of a
// feedback Nash equilibrium: with every other player held to the planner's
// strategy, each player's own best response (a single-player LQ problem
// solved here by the textbook Riccati recursion, independent of the
// planner's coupled solve) is exactly the planner's gain and feed-forward.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <random>

#include "planner/lq/lq_feedback_nash.hpp"
#include "planner/lq/lq_game.hpp"
#include "planner/prebuilt/kernels.hpp"
#include "planner/scenarios/intersection.hpp"

namespace vigil::planner {
namespace {

// The intersection's three players: unequal state sizes (6, 6, 4), so block
// offsets are exercised, and the steps under test are the ones its solver
// runs, from planner/prebuilt where the build has them. The random games
// are K = 5 steps long; the LQ step does not depend on the solver's horizon.
using P = scenario::IntersectionPlayers<double, 150>;
constexpr int K = 5, N = P::N, n = P::n, m = P::m, mi = 2;  // every model has 2 controls
using Mat = Eigen::Matrix<double, n, n>;
using Vec = Eigen::Matrix<double, n, 1>;
using Bi = Eigen::Matrix<double, n, mi>;  // B_i: player i's columns of the joint B
using Gi = Eigen::Matrix<double, mi, n>;
using Ui = Eigen::Matrix<double, mi, 1>;

// The game as plain dense data (fixed-size: EIGEN_NO_MALLOC is on). Player
// i's stage cost: 1/2 x'Q_i x + l_i'x + 1/2 u_i'R_i u_i + r_i'u_i.
struct DenseGame {
  std::array<Mat, K> A;  // block diagonal
  std::array<std::array<Bi, N>, K> B;
  std::array<std::array<Mat, N>, K + 1> Q;
  std::array<std::array<Vec, N>, K + 1> l;
  std::array<std::array<Ui, N>, K> R;  // diagonal
  std::array<std::array<Ui, N>, K> r;
};

template <int R, int C>
Eigen::Matrix<double, R, C> random_matrix(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> d(lo, hi);
  Eigen::Matrix<double, R, C> M;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) M(i, j) = d(rng);
  return M;
}

// A_i near identity (so 5 steps stay well scaled), random B_i, SPD Q_i
// coupling all players' states, positive diagonal R_i, random l_i, r_i.
DenseGame random_game(std::mt19937& rng) {
  DenseGame g;
  for (int k = 0; k <= K; ++k) {
    if (k < K) {
      g.A[k].setZero();
      static_for<N>([&](auto I) {
        constexpr int o = P::state_offset[I], ni = P::state_dim[I];
        g.A[k].block<ni, ni>(o, o) =
            Eigen::Matrix<double, ni, ni>::Identity() + random_matrix<ni, ni>(rng, -0.3, 0.3);
        g.B[k][I].setZero();
        g.B[k][I].template middleRows<ni>(o) = random_matrix<ni, mi>(rng, -1, 1);
        g.R[k][I] = random_matrix<mi, 1>(rng, 0.5, 2);
        g.r[k][I] = random_matrix<mi, 1>(rng, -1, 1);
      });
    }
    for (int i = 0; i < N; ++i) {
      const Mat M = random_matrix<n, n>(rng, -1, 1);
      g.Q[k][i] = M * M.transpose() / n + 0.1 * Mat::Identity();
      g.l[k][i] = random_matrix<n, 1>(rng, -1, 1);
    }
  }
  return g;
}

LinearModel<P> linear_model(const DenseGame& g, int k) {
  LinearModel<P> lin;
  static_for<N>([&](auto I) {
    constexpr int o = P::state_offset[I], ni = P::state_dim[I];
    std::get<I>(lin.A) = g.A[k].block<ni, ni>(o, o);
    std::get<I>(lin.B) = g.B[k][I].template middleRows<ni>(o);
  });
  return lin;
}

// quad.R and quad.r are in joint control order: player i's at control_offset[i].
QuadraticModel<P> quadratic_model(const DenseGame& g, int k) {
  QuadraticModel<P> q;
  q.set_zero();
  for (int i = 0; i < N; ++i) {
    q.Q[i] = g.Q[k][i];
    q.l[i] = g.l[k][i];
    if (k < K) {
      q.R.segment<mi>(P::control_offset[i]) = g.R[k][i];
      q.r.segment<mi>(P::control_offset[i]) = g.r[k][i];
    }
  }
  return q;
}

struct Strategies {
  std::array<Gain<P>, K> gain;  // u_k = -gain_k x_k - alpha_k
  std::array<Eigen::Matrix<double, m, 1>, K> alpha;
  ValueFunctions<P> V0;  // every player's value function at k = 0
  bool regularised = false;
  std::array<unsigned, K> joint{};  // the players each step solved as one game
};

// The planner's backward pass: the step the solver runs, or with
// coupled_only the joint recursion at every step, against which the cheaper
// forms are checked.
Strategies planner_solution(const DenseGame& g, bool coupled_only = false) {
  Strategies s;
  ValueFunctions<P> V;
  for (int i = 0; i < N; ++i) {
    V.Z[i] = g.Q[K][i];
    V.zeta[i] = g.l[K][i];
  }
  for (int k = K - 1; k >= 0; --k) {
    const auto lin = linear_model(g, k);
    const auto quad = quadratic_model(g, k);
    const auto r = coupled_only ? lq_coupled_step(lin, quad, V, s.gain[k], s.alpha[k])
                                : lq_feedback_nash_step(lin, quad, V, s.gain[k], s.alpha[k]);
    s.regularised |= r.regularised;
    s.joint[k] = r.joint;
  }
  s.V0 = V;
  return s;
}

int decoupled_steps(const Strategies& s) {
  return int(std::count(s.joint.begin(), s.joint.end(), 0u));
}

struct BestResponse {
  std::array<Gi, K> gain;
  std::array<Ui, K> alpha;
  Mat Z0;
  Vec z0;
};

// Player i's LQ problem with u_j = -P_j x - alpha_j fixed for j != i:
//   x' = At x + B_i u_i + c,  At = A - sum_j B_j P_j,  c = -sum_j B_j alpha_j,
// solved by completing the square on V(x) = 1/2 x'Z x + z'x.
BestResponse best_response(const DenseGame& g, const Strategies& s, int i) {
  BestResponse br;
  Mat Z = g.Q[K][i];
  Vec z = g.l[K][i];
  for (int k = K - 1; k >= 0; --k) {
    Mat At = g.A[k];
    Vec c = Vec::Zero();
    for (int j = 0; j < N; ++j) {
      if (j == i) continue;
      const int cj = P::control_offset[j];
      At -= g.B[k][j] * s.gain[k].middleRows<mi>(cj);
      c -= g.B[k][j] * s.alpha[k].segment<mi>(cj);
    }
    const Bi& B = g.B[k][i];
    const Eigen::Matrix<double, mi, mi> Huu =
        Eigen::Matrix<double, mi, mi>(g.R[k][i].asDiagonal()) + B.transpose() * Z * B;
    const Gi Hux = B.transpose() * Z * At;
    const Ui hu = g.r[k][i] + B.transpose() * (Z * c + z);
    const Eigen::LLT<Eigen::Matrix<double, mi, mi>> llt(Huu);
    br.gain[k] = llt.solve(Hux);
    br.alpha[k] = llt.solve(hu);
    const Mat Znew = g.Q[k][i] + At.transpose() * Z * At - Hux.transpose() * br.gain[k];
    z = g.l[k][i] + At.transpose() * (Z * c + z) - Hux.transpose() * br.alpha[k];
    Z = 0.5 * (Znew + Znew.transpose());
  }
  br.Z0 = Z;
  br.z0 = z;
  return br;
}

// Zeroes every block (a, b), a != b, of every Q_i unless both a and b are
// in `group`: the game then couples only the group's players.
void couple_only(DenseGame& g, unsigned group) {
  for (int k = 0; k <= K; ++k)
    for (int i = 0; i < N; ++i)
      static_for<N>([&](auto A) {
        static_for<N>([&](auto B) {
          constexpr int a = A, b = B;
          if constexpr (a != b) {
            if (in_group(group, a) && in_group(group, b)) return;
            constexpr int oa = P::state_offset[a], na = P::state_dim[a];
            constexpr int ob = P::state_offset[b], nb = P::state_dim[b];
            g.Q[k][i].block<na, nb>(oa, ob).setZero();
          }
        });
      });
}

// Relative error ||a - b|| / ||b||. The problems are well conditioned
// (R >= 0.5, Q >= 0.1 I, |A - I| <= 0.3): two different elimination orders
// agree to ~1e-13, so 1e-9 catches any wrong term while tolerating round-off.
template <typename A, typename B>
double rel_err(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}
constexpr double kTol = 1e-9;

// Trials 0-4 couple every player; 5-7 only the players 0 and 1, 0 and 2,
// 1 and 2 (the grouped step), 8 none (the decoupled step).
TEST(LqFeedbackNash, EachPlayersStrategyIsItsBestResponseToTheOthers) {
  std::mt19937 rng(41);
  constexpr unsigned groups[] = {0b011, 0b101, 0b110, 0b000};
  for (int trial = 0; trial < 9; ++trial) {
    DenseGame g = random_game(rng);
    if (trial >= 5) couple_only(g, groups[trial - 5]);
    const Strategies s = planner_solution(g);
    ASSERT_FALSE(s.regularised) << "trial " << trial;
    for (int k = 0; k < K; ++k)
      ASSERT_EQ(s.joint[k], trial < 5 ? (1u << N) - 1 : groups[trial - 5]) << "trial " << trial;
    for (int i = 0; i < N; ++i) {
      const BestResponse br = best_response(g, s, i);
      const int ci = P::control_offset[i];
      for (int k = 0; k < K; ++k) {
        EXPECT_LT(rel_err(s.gain[k].middleRows<mi>(ci), br.gain[k]), kTol)
            << "P of player " << i << ", step " << k << ", trial " << trial;
        EXPECT_LT(rel_err(s.alpha[k].segment<mi>(ci), br.alpha[k]), kTol)
            << "alpha of player " << i << ", step " << k << ", trial " << trial;
      }
      // The planner's value function is player i's optimal cost-to-go.
      EXPECT_LT(rel_err(s.V0.Z[i], br.Z0), kTol) << "Z of player " << i << ", trial " << trial;
      EXPECT_LT(rel_err(s.V0.zeta[i], br.z0), kTol)
          << "zeta of player " << i << ", trial " << trial;
    }
  }
}

// The merit of math.md §6.5 is the squared gradient of each J_i in its own
// controls with the others on their feedback. Along the LQ equilibrium's own
// trajectory (from any x_0) each player's controls minimise its J_i given the
// others, so that gradient is zero: evaluated with the cost gradients at the
// trajectory, l_i + Q_i x_k and r_i + R_i u_i,k, the merit vanishes. A
// perturbed feed-forward must show.
TEST(LqFeedbackNash, FeedbackGradientVanishesAlongTheEquilibriumTrajectory) {
  std::mt19937 rng(42);
  const DenseGame g = random_game(rng);
  const Strategies s = planner_solution(g);
  ASSERT_FALSE(s.regularised);
  const Vec x0 = random_matrix<n, 1>(rng, -1, 1);

  auto merit_along = [&](const std::array<Eigen::Matrix<double, m, 1>, K>& alpha, double& scale) {
    std::array<Vec, K + 1> x;
    std::array<Eigen::Matrix<double, m, 1>, K> u;
    x[0] = x0;
    for (int k = 0; k < K; ++k) {
      u[k] = -s.gain[k] * x[k] - alpha[k];
      x[k + 1] = g.A[k] * x[k];
      for (int j = 0; j < N; ++j) x[k + 1] += g.B[k][j] * u[k].segment<mi>(P::control_offset[j]);
    }
    std::array<Vec, N> lambda;
    for (int i = 0; i < N; ++i) lambda[i] = g.l[K][i] + g.Q[K][i] * x[K];
    double merit = 0;
    scale = 0;
    for (int k = K - 1; k >= 0; --k) {
      QuadraticModel<P> q = quadratic_model(g, k);
      for (int i = 0; i < N; ++i) q.l[i] += g.Q[k][i] * x[k];
      q.r += q.R.cwiseProduct(u[k]);
      scale += q.r.squaredNorm();
      merit += feedback_gradient_step(linear_model(g, k), q, s.gain[k], lambda);
    }
    return merit;
  };

  double scale = 0;
  const double merit = merit_along(s.alpha, scale);
  ASSERT_GT(scale, 1.0) << "the cost gradients must not vanish trivially";
  // Round-off leaves gradients of ~1e-14 relative, squared ~1e-28.
  EXPECT_LT(merit, 1e-20 * scale);

  auto perturbed = s.alpha;
  perturbed[2](0) += 1e-3;  // player 0 deviates once
  double scale_p = 0;
  const double merit_p = merit_along(perturbed, scale_p);
  EXPECT_GT(merit_p, 1e-10 * scale_p);
}

// Where no cost couples the players (every Q_i block diagonal, from the
// terminal step on), the step is solved player by player; it must agree
// with the coupled recursion on the joint state, and it must be chosen
// only there: one coupling entry at K sends every step to a joint solve of
// the players it couples.
TEST(LqFeedbackNash, DecoupledStepMatchesTheCoupledOne) {
  std::mt19937 rng(43);
  DenseGame g = random_game(rng);
  for (int k = 0; k <= K; ++k)
    for (int i = 0; i < N; ++i) {
      Mat blocks = Mat::Zero();
      static_for<N>([&](auto J) {
        constexpr int o = P::state_offset[J], nj = P::state_dim[J];
        blocks.block<nj, nj>(o, o) = g.Q[k][i].block<nj, nj>(o, o);
      });
      g.Q[k][i] = blocks;
    }
  const Strategies a = planner_solution(g), b = planner_solution(g, true);
  EXPECT_EQ(decoupled_steps(a), K);
  EXPECT_EQ(decoupled_steps(b), 0);
  for (int k = 0; k < K; ++k) {
    EXPECT_LT(rel_err(a.gain[k], b.gain[k]), 1e-12) << "step " << k;
    EXPECT_LT(rel_err(a.alpha[k], b.alpha[k]), 1e-12) << "step " << k;
  }
  for (int i = 0; i < N; ++i) {
    EXPECT_LT(rel_err(a.V0.Z[i], b.V0.Z[i]), 1e-12) << "player " << i;
    EXPECT_LT(rel_err(a.V0.zeta[i], b.V0.zeta[i]), 1e-12) << "player " << i;
    EXPECT_EQ(coupled_players<P>(a.V0.Z[i]), 0u);
  }

  // Entries at K coupling players 0 and 1, then 1 and 2: every step solves
  // those players as one game, then all three on the coupled step itself.
  g.Q[K][0](0, P::state_offset[1]) = g.Q[K][0](P::state_offset[1], 0) = 0.01;
  const Strategies c = planner_solution(g), d = planner_solution(g, true);
  EXPECT_EQ(decoupled_steps(c), 0);
  for (int k = 0; k < K; ++k) {
    EXPECT_EQ(c.joint[k], 0b011u) << "step " << k;
    EXPECT_LT(rel_err(c.gain[k], d.gain[k]), 1e-12) << "step " << k;
  }
  g.Q[K][2](P::state_offset[1], P::state_offset[2]) =
      g.Q[K][2](P::state_offset[2], P::state_offset[1]) = 0.01;
  const Strategies e = planner_solution(g), f = planner_solution(g, true);
  for (int k = 0; k < K; ++k) {
    EXPECT_EQ(e.joint[k], 0b111u) << "step " << k;
    EXPECT_EQ(e.gain[k], f.gain[k]) << "step " << k;
  }
}

// In a decoupled game where the players other than j cost j's states
// alike (as the state regularisation alone does), their values on j's
// block are the same numbers, and the step carries them once and copies
// them. The copies must be what the coupled recursion gives, and sharing
// must stop where one outsider's cost there differs (here from step 2 on,
// player 2 on player 0's block).
TEST(LqFeedbackNash, OutsidersWithTheSameCostOnABlockGetTheCoupledStepsValue) {
  std::mt19937 rng(45);
  DenseGame g = random_game(rng);
  for (int k = 0; k <= K; ++k)
    for (int i = 0; i < N; ++i) {
      Mat blocks = Mat::Zero();
      static_for<N>([&](auto J) {
        constexpr int j = J, o = P::state_offset[j], nj = P::state_dim[j];
        const int first_outsider = j == 0 ? 1 : 0;  // the others copy its cost on block j
        const int source = i == j ? i : first_outsider;
        blocks.block<nj, nj>(o, o) = g.Q[k][source].block<nj, nj>(o, o);
        g.l[k][i].segment<nj>(o) = g.l[k][source].segment<nj>(o);
      });
      g.Q[k][i] = blocks;
    }
  constexpr int o0 = P::state_offset[0];
  for (int k = 0; k <= 2; ++k) g.Q[k][2](o0 + 1, o0 + 1) += 0.5;

  const Strategies a = planner_solution(g), b = planner_solution(g, true);
  for (int k = 0; k < K; ++k) {
    EXPECT_EQ(a.joint[k], 0u) << "step " << k;
    EXPECT_LT(rel_err(a.gain[k], b.gain[k]), 1e-12) << "step " << k;
    EXPECT_LT(rel_err(a.alpha[k], b.alpha[k]), 1e-12) << "step " << k;
  }
  for (int i = 0; i < N; ++i) {
    EXPECT_LT(rel_err(a.V0.Z[i], b.V0.Z[i]), 1e-12) << "player " << i;
    EXPECT_LT(rel_err(a.V0.zeta[i], b.V0.zeta[i]), 1e-12) << "player " << i;
  }
  const auto on_block = [&](int i, int j) {
    return a.V0.Z[i].block(P::state_offset[j], P::state_offset[j], P::state_dim[j],
                           P::state_dim[j]);
  };
  EXPECT_TRUE(on_block(0, 1) == on_block(2, 1)) << "outsiders alike on player 1's block";
  EXPECT_FALSE(on_block(1, 0) == on_block(2, 0)) << "player 2 costs player 0's block otherwise";
}

// Where the Q_i couple only a group of players, the group is solved as a
// game of its own and the others player by player; it must agree with the
// coupled recursion on the joint state, at every step, for each group.
TEST(LqFeedbackNash, GroupedStepMatchesTheCoupledOne) {
  for (unsigned group : {0b011u, 0b101u, 0b110u}) {
    std::mt19937 rng(44 + group);
    DenseGame g = random_game(rng);
    couple_only(g, group);
    ValueFunctions<P> Va, Vb, Vc;
    for (int i = 0; i < N; ++i) {
      Va.Z[i] = Vb.Z[i] = Vc.Z[i] = g.Q[K][i];
      Va.zeta[i] = Vb.zeta[i] = Vc.zeta[i] = g.l[K][i];
    }
    Gain<P> ga, gb, gc;
    Eigen::Matrix<double, m, 1> aa, ab, ac;
    unsigned carried = (1u << N) - 1;
    for (int k = K - 1; k >= 0; --k) {
      const auto lin = linear_model(g, k);
      const auto quad = quadratic_model(g, k);
      const auto ra = lq_feedback_nash_step(lin, quad, Va, ga, aa);
      const auto rb = lq_coupled_step(lin, quad, Vb, gb, ab);
      // The solver passes each step's joint on instead of reading the Z_i'.
      carried = lq_feedback_nash_step(lin, quad, Vc, gc, ac, carried).joint;
      EXPECT_EQ(carried, group) << "step " << k;
      EXPECT_EQ(gc, ga) << "step " << k;
      EXPECT_EQ(ra.joint, group) << "step " << k;
      EXPECT_EQ(rb.joint, (1u << N) - 1);
      EXPECT_LT(rel_err(ga, gb), 1e-12) << "group " << group << ", step " << k;
      EXPECT_LT(rel_err(aa, ab), 1e-12) << "group " << group << ", step " << k;
      for (int i = 0; i < N; ++i) {
        EXPECT_LT(rel_err(Va.Z[i], Vb.Z[i]), 1e-12) << "group " << group << ", player " << i;
        EXPECT_LT(rel_err(Va.zeta[i], Vb.zeta[i]), 1e-12) << "group " << group << ", player " << i;
      }
      EXPECT_EQ(coupled_players<P>(Va.Z[0]) & ~group, 0u) << "step " << k;
    }
  }
}

}  // namespace
}  // namespace vigil::planner
