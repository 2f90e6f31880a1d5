#pragma once
// Linearise the joint dynamics and quadraticise every player's cost at one
// step (math.md §6.2-3), including the owners' augmented-Lagrangian terms.
#include <tuple>

#include "planner/constraints/constraint_rows.hpp"
#include "planner/core/static_for.hpp"
#include "planner/costs/cost_terms.hpp"
#include "planner/dynamics/integrator.hpp"
#include "planner/lq/lq_game.hpp"
#include "planner/solver/game_spec.hpp"

namespace vigil::planner {

enum class Order { value, gradient, hessian };

// Whether one step's RK4 stage partials determine its linearisation: one
// RK4 sub-step per step (the default). Otherwise nothing is recorded.
template <typename Spec>
bool records_stages(const Spec& spec) {
  return spec.discretisation.integrator == Integrator::rk4 && spec.discretisation.substeps == 1;
}

// x_{k+1} = f(x_k, u_k) for all players; A and B blocks when lin != nullptr;
// the stages' partials in *stages when stages != nullptr and
// records_stages(spec), for joint_linearisation at the same (x_k, u_k).
template <typename Spec>
void joint_step(const Spec& spec, const typename Spec::P::State& x,
                const typename Spec::P::Control& u, typename Spec::P::State& x_next,
                LinearModel<typename Spec::P>* lin,
                typename Spec::P::StagePartials* stages = nullptr) {
  using P = typename Spec::P;
  static_for<P::N>([&](auto I) {
    constexpr int i = I, oi = P::state_offset[i], ci = P::control_offset[i];
    using M = typename P::template Model<i>;
    const typename M::State xi = x.template segment<M::kStates>(oi);
    const typename M::Control ui = u.template segment<M::kControls>(ci);
    typename M::State xn;
    discrete_step(std::get<i>(spec.models), spec.discretisation, spec.dt_s, xi, ui, xn,
                  lin ? &std::get<i>(lin->A) : nullptr, lin ? &std::get<i>(lin->B) : nullptr,
                  stages ? &std::get<i>(*stages) : nullptr);
    x_next.template segment<M::kStates>(oi) = xn;
  });
}

// A and B blocks of joint_step at the (x_k, u_k) whose stages it recorded
// (records_stages(spec)): the same bits, without evaluating the stages again.
template <typename Spec>
void joint_linearisation(const Spec& spec, const typename Spec::P::StagePartials& stages,
                         LinearModel<typename Spec::P>& lin) {
  using P = typename Spec::P;
  static_for<P::N>([&](auto I) {
    constexpr int i = I;
    rk4_jacobian(std::get<i>(spec.models), spec.dt_s, std::get<i>(stages), std::get<i>(lin.A),
                 std::get<i>(lin.B));
  });
}

// The players whose blocks a residual's Gauss-Newton term w g g' joins: bit i
// for each player with a non-zero gradient entry, when there are two or more.
template <typename P, typename Scalar>
unsigned couples(const Residual<Scalar>& res) {
  unsigned players = 0;
  for (int a = 0; a < res.count; ++a) {
    if (res.grad[a] == Scalar(0)) continue;
    int i = 0;
    while (i + 1 < P::N && res.index[a] >= P::state_offset[i + 1]) ++i;
    players |= 1u << i;
  }
  return (players & (players - 1)) != 0 ? players : 0u;
}

// Every player's cost model at step k (u == nullptr at the terminal step K).
// Multipliers and penalties enter only for k >= 1: x_0 is fixed. The
// penalties hold each row to c + backoff <= 0 (SolverOptions::constraint_backoff).
template <typename Spec, typename Row>
void quadraticise(const Spec& spec, int k, const typename Spec::P::State& x,
                  const typename Spec::P::Control* u, const Row* lambda, const Row* mu, Order order,
                  QuadraticModel<typename Spec::P>& q,
                  typename Spec::Scalar backoff = typename Spec::Scalar(0),
                  bool regularise = true) {
  using Scalar = typename Spec::Scalar;
  using P = typename Spec::P;
  q.set_zero();
  const bool grad = order != Order::value;
  const bool hess = order == Order::hessian;
  unsigned coupling = 0;
  // A player's lane term and lane row look up the same nearest point.
  std::array<NearestPoint<Scalar>, P::N> lane_point;
  unsigned found = 0;
  const auto lane_point_of = [&](int i) {
    if ((found & (1u << i)) == 0) {
      const int oi = P::state_offset[i];
      lane_point[i] =
          nearest_point(spec.lanes[i], Eigen::Matrix<Scalar, 2, 1>(x(oi + kPx), x(oi + kPy)));
      found |= 1u << i;
    }
    return &lane_point[i];
  };
  ResidualPair<Scalar> res;
  for (int t = 0; t < spec.num_terms; ++t) {
    const auto& term = spec.terms[t];
    if (!term_active(term, k, spec.window[term.player])) continue;
    term_residuals(spec, term, x, res,
                   term.kind == TermKind::lane_centre ? lane_point_of(term.player) : nullptr);
    for (int a = 0; a < res.count; ++a) {
      accumulate(res.r[a], term.weight, q.value[term.player], grad ? &q.l[term.player] : nullptr,
                 hess ? &q.Q[term.player] : nullptr);
      if (hess && term.weight != Scalar(0)) coupling |= couples<P>(res.r[a]);
    }
  }
  if (lambda != nullptr && k >= 1) {
    for (int r = 0; r < spec.num_rows; ++r) {
      const auto& row = spec.rows[r];
      auto c = constraint_value(spec, row, x,
                                row.kind == RowKind::lane ? lane_point_of(row.owner) : nullptr);
      c.value += backoff;
      if (accumulate_penalty(c, (*lambda)[r], (*mu)[r], q.value[row.owner],
                             grad ? &q.l[row.owner] : nullptr, hess ? &q.Q[row.owner] : nullptr) &&
          hess && (*mu)[r] != Scalar(0))
        coupling |= couples<P>(c);
    }
  }
  if (hess) q.coupling = coupling;
  if (u != nullptr) {
    // 1/2 u_i' R_ii u_i with R diagonal: gradient R u, Hessian R.
    q.r = spec.input_weight.cwiseProduct(*u);
    q.R = spec.input_weight;
    static_for<P::N>([&](auto I) {
      constexpr int i = I, ci = P::control_offset[i], mi = P::control_dim[i];
      const auto ui = u->template segment<mi>(ci);
      const auto wi = spec.input_weight.template segment<mi>(ci);
      q.value[i] += Scalar(0.5) * ui.cwiseProduct(wi).dot(ui);
    });
    if (hess && regularise) q.R.array() += spec.control_regularisation;
  }
  if (hess && regularise && spec.state_regularisation != Scalar(0))
    for (int i = 0; i < P::N; ++i) q.Q[i].diagonal().array() += spec.state_regularisation;
}

}  // namespace vigil::planner
