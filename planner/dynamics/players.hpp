#pragma once
// The joint system of N decoupled players (math.md §1): x = (x_1, ..., x_N),
// u = (u_1, ..., u_N). Offsets and sizes are compile-time so that every
// per-player block stays a fixed-size Eigen type.
#include <Eigen/Core>
#include <array>
#include <tuple>

#include "planner/dynamics/integrator.hpp"

namespace vigil::planner {

template <typename Scalar_, int K_, typename... Models>
struct Players {
  using Scalar = Scalar_;
  static constexpr int N = int(sizeof...(Models));
  static constexpr int K = K_;  // horizon, steps
  static constexpr int n = (Models::kStates + ...);
  static constexpr int m = (Models::kControls + ...);
  static constexpr std::array<int, N> state_dim{Models::kStates...};
  static constexpr std::array<int, N> control_dim{Models::kControls...};
  static constexpr std::array<bool, N> has_steering{Models::kHasSteering...};
  static constexpr std::array<int, N> steering_index{Models::kSteeringIndex...};
  static constexpr std::array<const char*, N> model_name{Models::kName...};

  static constexpr std::array<int, N> offsets(const std::array<int, N>& dims) {
    std::array<int, N> off{};
    int acc = 0;
    for (int i = 0; i < N; ++i) {
      off[i] = acc;
      acc += dims[i];
    }
    return off;
  }
  static constexpr std::array<int, N> state_offset = offsets(state_dim);
  static constexpr std::array<int, N> control_offset = offsets(control_dim);

  template <int I>
  using Model = std::tuple_element_t<I, std::tuple<Models...>>;

  using State = Eigen::Matrix<Scalar, n, 1>;
  using Control = Eigen::Matrix<Scalar, m, 1>;
  using ModelTuple = std::tuple<Models...>;
  // Per-player Jacobian blocks of the joint map: A = blkdiag(A_i), B_i = b_i in i's rows.
  using StateBlocks = std::tuple<typename Models::StateJacobian...>;
  using ControlBlocks = std::tuple<typename Models::ControlJacobian...>;
  // Every player's RK4 stage partials of one step (rk4_substep).
  using StagePartials = std::tuple<Rk4Partials<Models>...>;

  static_assert(N >= 1, "a game needs players");
  static_assert(K >= 1, "a horizon needs steps");
};

}  // namespace vigil::planner
