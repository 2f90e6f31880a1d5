#pragma once
// Floating-point operations of one step of the LQ feedback Nash recursion,
// counted from the block sizes it multiplies (a multiply-add is 2 flops),
// so the benchmark can report achieved GFLOP/s of the backward pass. The
// step solves the players in `joint` as one game (the coupled step when
// that is all of them, lq_grouped_step for some) and every other player on
// its own block (lq_decoupled_step when that is none of them).
namespace vigil::bench {

constexpr bool in(unsigned joint, int i) { return ((joint >> i) & 1u) != 0; }

// The coupled recursion on the players in `group`, on their states only.
template <typename P>
constexpr double group_flops(unsigned group) {
  double n = 0, m = 0;
  for (int j = 0; j < P::N; ++j)
    if (in(group, j)) {
      n += P::state_dim[j];
      m += P::control_dim[j];
    }
  double f = 2.0 / 3.0 * m * m * m + 2 * m * m * (n + 1);  // LU and solve
  for (int i = 0; i < P::N; ++i) {
    if (!in(group, i)) continue;
    const double ni = P::state_dim[i], mi = P::control_dim[i];
    f += 2 * mi * ni * n;          // b_i' Z_i[i,:]
    f += 2.0 * ni * mi * (n + 1);  // F, beta: player i's rows
    for (int j = 0; j < P::N; ++j) {
      if (!in(group, j)) continue;
      const double nj = P::state_dim[j], mj = P::control_dim[j];
      f += 2 * mi * nj * mj + 2 * mi * nj * nj;  // S_ij, Y_ij
    }
    // Z' F, the upper triangle of [F; P_i]' [Z' F; R P_i], zeta
    f += 2 * n * n * n + n * (n + 1) * (n + mi) + 6 * n * n;
  }
  // every outsider's value on the group's states: Z' F, F' (Z' F), zeta
  for (int i = 0; i < P::N; ++i)
    if (!in(group, i) && group != 0) f += 2 * n * n * n + n * (n + 1) * n + 6 * n * n;
  return f;
}

template <typename P>
constexpr double lq_step_flops(unsigned joint) {
  double f = joint != 0 ? group_flops<P>(joint) : 0;
  for (int b = 0; b < P::N; ++b) {  // each outsider's own block
    if (in(joint, b)) continue;
    const double nb = P::state_dim[b], mb = P::control_dim[b];
    // b_b' Z_bb, S_bb, Y_bb, LU and solve
    f += 2 * mb * nb * nb + 2 * mb * nb * mb + 2 * mb * nb * (nb + 1) + 2.0 / 3.0 * mb * mb * mb +
         2 * mb * mb * (nb + 1);
    // every player's value on the block: F_b, beta_b, zeta, Z F, F' (Z F)
    f += P::N * (2 * nb * mb * (nb + 1) + 6 * nb * nb + 4 * nb * nb * nb);
    f += 2 * nb * mb * (nb + 1);  // its own P_bb' (R alpha - r), P_bb' R P_bb
  }
  return f;
}

}  // namespace vigil::bench
