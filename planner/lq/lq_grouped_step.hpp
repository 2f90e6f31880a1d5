#pragma once
// The LQ feedback Nash step where cost terms couple only some players: the
// group is solved as a game of its own on its own states, every player
// outside it as in the decoupled step. In the intersection at T_adv = 0 the
// one coupling left at the solution is the ego's proximity row to the
// pedestrian, at one step; before it every step couples the ego and the
// pedestrian but not the left turner, so the joint recursion would carry a
// 16-state value function where a 10-state one and a 6-state one suffice.
#include <Eigen/Core>
#include <array>
#include <tuple>
#include <type_traits>
#include <utility>

#include "planner/core/static_for.hpp"
#include "planner/dynamics/players.hpp"
#include "planner/lq/lq_coupled_step.hpp"
#include "planner/lq/lq_decoupled_step.hpp"
#include "planner/lq/lq_game.hpp"

namespace vigil::planner {

constexpr int count_players(unsigned mask) {
  int c = 0;
  for (; mask != 0; mask &= mask - 1) ++c;
  return c;
}

constexpr bool in_group(unsigned mask, int i) { return ((mask >> i) & 1u) != 0; }

namespace detail {
template <typename Scalar, int K, typename Tuple>
struct PlayersOf;
template <typename Scalar, int K, typename... Models>
struct PlayersOf<Scalar, K, std::tuple<Models...>> {
  using type = Players<Scalar, K, Models...>;
};
template <typename P, unsigned Mask, int... Is>
auto models_in(std::integer_sequence<int, Is...>) -> decltype(std::tuple_cat(
    std::declval<std::conditional_t<in_group(Mask, Is), std::tuple<typename P::template Model<Is>>,
                                    std::tuple<>>>()...));
}  // namespace detail

// The players of P in Mask, in their order, as a game of their own.
template <typename P, unsigned Mask>
using Group = typename detail::PlayersOf<typename P::Scalar, P::K,
                                         decltype(detail::models_in<P, Mask>(
                                             std::make_integer_sequence<int, P::N>{}))>::type;

// member[g]: the index in P of the group's g-th player.
template <typename P, unsigned Mask>
constexpr std::array<int, count_players(Mask)> group_members() {
  std::array<int, count_players(Mask)> member{};
  int g = 0;
  for (int i = 0; i < P::N; ++i)
    if (in_group(Mask, i)) member[g++] = i;
  return member;
}

// Calls copy(full block, group block) for each block of an n x n matrix
// (or n-vector) of P that lies in the group's rows and columns, with the
// matching block of the group's own matrix (or vector).
template <typename P, unsigned Mask, typename Full, typename Part, typename Copy>
void for_group_blocks(Full& full, Part& part, Copy&& copy) {
  using G = Group<P, Mask>;
  constexpr auto member = group_members<P, Mask>();
  static_for<G::N>([&](auto A) {
    constexpr int oa = P::state_offset[member[A]], ga = G::state_offset[A], na = G::state_dim[A];
    if constexpr (std::decay_t<Full>::ColsAtCompileTime == 1) {
      copy(full.template segment<na>(oa), part.template segment<na>(ga));
    } else {
      static_for<G::N>([&](auto B) {
        constexpr int ob = P::state_offset[member[B]], gb = G::state_offset[B];
        constexpr int nb = G::state_dim[B];
        copy(full.template block<na, nb>(oa, ob), part.template block<na, nb>(ga, gb));
      });
    }
  });
}

// The group's rows and columns of an n x n matrix of P, and back.
template <typename P, unsigned Mask, typename Full, typename Part>
void gather_group(const Full& full, Part& part) {
  for_group_blocks<P, Mask>(full, part, [](const auto& f, auto&& g) { g = f; });
}

template <typename P, unsigned Mask, typename Part, typename Full>
void scatter_group(const Part& part, Full& full) {
  for_group_blocks<P, Mask>(full, part, [](auto&& f, const auto& g) { f = g; });
}

// The group's linear and quadratic models and value functions, for its own players.
template <typename P, unsigned Mask>
void gather_group_game(const LinearModel<P>& lin, const QuadraticModel<P>& quad,
                       const ValueFunctions<P>& V, LinearModel<Group<P, Mask>>& lin_g,
                       QuadraticModel<Group<P, Mask>>& quad_g,
                       ValueFunctions<Group<P, Mask>>& V_g) {
  using G = Group<P, Mask>;
  constexpr auto member = group_members<P, Mask>();
  static_for<G::N>([&](auto A) {
    constexpr int a = member[A], ca = P::control_offset[a];
    constexpr int ga = G::control_offset[A], ma = G::control_dim[A];
    std::get<A>(lin_g.A) = std::get<a>(lin.A);
    std::get<A>(lin_g.B) = std::get<a>(lin.B);
    quad_g.R.template segment<ma>(ga) = quad.R.template segment<ma>(ca);
    quad_g.r.template segment<ma>(ga) = quad.r.template segment<ma>(ca);
    quad_g.value[A] = quad.value[a];
    gather_group<P, Mask>(quad.Q[a], quad_g.Q[A]);
    gather_group<P, Mask>(quad.l[a], quad_g.l[A]);
    gather_group<P, Mask>(V.Z[a], V_g.Z[A]);
    gather_group<P, Mask>(V.zeta[a], V_g.zeta[A]);
  });
}

// Player i, outside the group, on the group's states: no strategy of its
// own acts there, so only the group's closed loop carries its value back:
//   zeta_i[G] = F_G'(zeta_i[G] + Z_i[G,G] beta_G) + l_i[G]
//   Z_i[G,G]  = F_G' Z_i[G,G] F_G + Q_i[G,G]
template <typename P, unsigned Mask, int i, typename Fg, typename Bg>
void carry_outsider_value(const QuadraticModel<P>& quad, const Fg& F, const Bg& beta,
                          ValueFunctions<P>& V) {
  using Scalar = typename P::Scalar;
  constexpr int ng = Group<P, Mask>::n;
  Eigen::Matrix<Scalar, ng, ng> Z, Q;
  Eigen::Matrix<Scalar, ng, 1> zeta, l;
  gather_group<P, Mask>(V.Z[i], Z);
  gather_group<P, Mask>(V.zeta[i], zeta);
  gather_group<P, Mask>(quad.Q[i], Q);
  gather_group<P, Mask>(quad.l[i], l);
  carry_value(F, beta, Q, l, Z, zeta);
  scatter_group<P, Mask>(Z, V.Z[i]);
  scatter_group<P, Mask>(zeta, V.zeta[i]);
}

// The step where every Q_i and Z_i' couples only the players in Mask (and
// those not in it with nobody): S, P and F are then block diagonal between
// the group and each outsider, and each Z_i stays so. The result equals
// the coupled step's up to rounding (test
// LqFeedbackNash.GroupedStepMatchesTheCoupledOne). False, with nothing
// written to V, when an outsider's S_ii is near-singular: the coupled step
// then regularises.
template <typename P, unsigned Mask>
bool lq_grouped_step(const LinearModel<P>& lin, const QuadraticModel<P>& quad, ValueFunctions<P>& V,
                     Gain<P>& gain, Eigen::Matrix<typename P::Scalar, P::m, 1>& alpha,
                     LqStepResult<P>& result) {
  using Scalar = typename P::Scalar;
  using G = Group<P, Mask>;
  constexpr int N = P::N;
  constexpr auto member = group_members<P, Mask>();
  static_assert(G::N >= 2 && G::N < N, "a group of some players, not all");

  bool well_posed = true;
  gain.setZero();
  static_for<N>([&](auto I) {
    if constexpr (!in_group(Mask, I))
      well_posed = own_block_strategy<P, I>(lin, quad, V, gain, alpha) && well_posed;
  });
  if (!well_posed) return false;

  LinearModel<G> lin_g;
  QuadraticModel<G> quad_g;
  ValueFunctions<G> V_g;
  gather_group_game<P, Mask>(lin, quad, V, lin_g, quad_g, V_g);
  Gain<G> gain_g;
  Eigen::Matrix<Scalar, G::m, 1> alpha_g;
  Eigen::Matrix<Scalar, G::n, G::n> F_g;  // the group's closed loop
  Eigen::Matrix<Scalar, G::n, 1> beta_g;
  result.regularised =
      lq_coupled_step(lin_g, quad_g, V_g, gain_g, alpha_g, F_g, beta_g).regularised;
  result.joint = Mask;
  static_for<G::N>([&](auto A) {
    constexpr int a = member[A], ca = P::control_offset[a];
    constexpr int ga = G::control_offset[A], ma = G::control_dim[A];
    alpha.template segment<ma>(ca) = alpha_g.template segment<ma>(ga);
    static_for<G::N>([&](auto B) {
      constexpr int ob = P::state_offset[member[B]], gb = G::state_offset[B];
      constexpr int nb = G::state_dim[B];
      gain.template block<ma, nb>(ca, ob) = gain_g.template block<ma, nb>(ga, gb);
    });
    scatter_group<P, Mask>(V_g.Z[A], V.Z[a]);
    scatter_group<P, Mask>(V_g.zeta[A], V.zeta[a]);
  });

  static_for<N>([&](auto I) {
    if constexpr (!in_group(Mask, I)) carry_outsider_value<P, Mask, I>(quad, F_g, beta_g, V);
  });
  static_for<N>([&](auto J) {
    if constexpr (!in_group(Mask, J)) decoupled_block_values<P, J>(lin, quad, V, gain, alpha);
  });
  return true;
}

}  // namespace vigil::planner
