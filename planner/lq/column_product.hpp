#pragma once
// out = a b for small fixed-size matrices, one column of out at a time:
// out(:, c) = sum_k a(:, k) b(k, c), with that column held in registers
// while it accumulates. Eigen's lazyProduct evaluates each packet of out as
// its own dot product over k, so every b(k, c) is re-broadcast once per
// packet and the partial sums go through memory: for 16 x 16 x 16 this form
// takes ~30 % fewer instructions (SSE2). The sum runs over k in the same
// order as lazyProduct's, so the result is the same to the bit.
#include <Eigen/Core>

namespace vigil::planner {

template <typename A, typename B, typename Out>
void column_product(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                    const Eigen::MatrixBase<Out>& out_) {
  using Scalar = typename A::Scalar;
  constexpr int rows = A::RowsAtCompileTime, depth = A::ColsAtCompileTime;
  static_assert(rows > 0 && depth > 0 && int(B::RowsAtCompileTime) == depth,
                "fixed sizes, inner dimensions equal");
  static_assert(int(Out::RowsAtCompileTime) == rows &&
                    int(Out::ColsAtCompileTime) == int(B::ColsAtCompileTime),
                "out is a x b");
  // Eigen's idiom for writing through an expression (a block) passed by const ref.
  Eigen::MatrixBase<Out>& out = const_cast<Eigen::MatrixBase<Out>&>(out_);
  for (int c = 0; c < B::ColsAtCompileTime; ++c) {
    Eigen::Matrix<Scalar, rows, 1> acc = a.col(0) * b(0, c);
    for (int k = 1; k < depth; ++k) acc += a.col(k) * b(k, c);
    out.col(c) = acc;
  }
}

}  // namespace vigil::planner
