#pragma once
// Floating-point operations of one step of the LQ feedback Nash recursion,
// coupled (lq_coupled_step) or player by player (lq_decoupled_step),
// counted from the block sizes it multiplies (a multiply-add is 2 flops),
// so the benchmark can report achieved GFLOP/s of the backward pass.
namespace vigil::bench {

template <typename P>
constexpr double lq_step_flops() {
  const double n = P::n, m = P::m;
  double f = 0;
  for (int i = 0; i < P::N; ++i) {
    const double ni = P::state_dim[i], mi = P::control_dim[i];
    f += 2 * mi * ni * n;  // b_i' Z_i[i,:]
    for (int j = 0; j < P::N; ++j) {
      const double nj = P::state_dim[j], mj = P::control_dim[j];
      f += 2 * mi * nj * mj + 2 * mi * nj * nj;  // S_ij, Y_ij
    }
  }
  f += 2.0 / 3.0 * m * m * m + 2 * m * m * (n + 1);  // LU and solve
  for (int j = 0; j < P::N; ++j)
    f += 2.0 * P::state_dim[j] * P::control_dim[j] * (n + 1);  // F, beta
  for (int i = 0; i < P::N; ++i) {
    const double mi = P::control_dim[i];
    // Z' F, the upper triangle of [F; P_i]' [Z' F; R P_i], zeta
    f += 2 * n * n * n + n * (n + 1) * (n + mi) + 6 * n * n;
  }
  return f;
}

template <typename P>
constexpr double lq_decoupled_step_flops() {
  double f = 0;
  for (int i = 0; i < P::N; ++i) {
    const double ni = P::state_dim[i], mi = P::control_dim[i];
    // b_i' Z_ii, S_ii, Y_ii, LU and solve
    f += 2 * mi * ni * ni + 2 * mi * ni * mi + 2 * mi * ni * (ni + 1) + 2.0 / 3.0 * mi * mi * mi +
         2 * mi * mi * (ni + 1);
    for (int j = 0; j < P::N; ++j) {
      const double nj = P::state_dim[j], mj = P::control_dim[j];
      // F_j, beta_j, zeta, Z F, F' (Z F)
      f += 2 * nj * mj * (nj + 1) + 6 * nj * nj + 4 * nj * nj * nj;
      if (i == j) f += 2 * nj * mj * (nj + 1);  // P_ii' (R alpha - r), P_ii' R P_ii
    }
  }
  return f;
}

}  // namespace vigil::bench
