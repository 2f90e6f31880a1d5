#pragma once
// Small helpers shared by the solver tests: readable gtest output for the
// status enums, and "is everything the caller reads finite".
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>

#include "../math_md_reference.hpp"
#include "planner/core/status.hpp"
#include "planner/solver/constraint_state.hpp"
#include "planner/solver/game_spec.hpp"

namespace vigil::planner {

// Found by ADL, so EXPECT_EQ prints "converged" rather than a byte dump.
inline void PrintTo(SolveStatus s, std::ostream* os) { *os << to_string(s); }
inline void PrintTo(InputError e, std::ostream* os) { *os << to_string(e); }

namespace test {

// Trajectory, controls and feedback gains of the stored solution.
template <typename WS>
bool solution_is_finite(const WS& ws) {
  constexpr int K = WS::K;
  for (int k = 0; k <= K; ++k)
    if (!ws.solution.x[k].allFinite()) return false;
  for (int k = 0; k < K; ++k)
    if (!ws.solution.u[k].allFinite() || !ws.gain[k].allFinite()) return false;
  return true;
}

// The worst row of a plan, as the solver's stats count it (from step 1).
template <typename Spec, typename Traj>
double plan_violation(const Spec& spec, const Traj& plan) {
  using Rows = std::array<typename Spec::Scalar, Spec::kMaxRows>;
  return double(max_violation(spec, plan, 1, static_cast<Rows*>(nullptr)).max);
}

// The worst row of the returned plan over steps 1..K, computed here from
// math.md §5 and §2's state layout (x, y, theta, v, then a car's phi), not by
// the planner's constraint code: the solver's own max_violation is what its
// status was judged on, so checking the status against it could not fail.
template <typename Spec, typename WS>
double plan_violation_by_math_md(const Spec& spec, const WS& ws) {
  double worst = -1e300;
  for (int k = 1; k <= Spec::P::K; ++k)
    for (int r = 0; r < spec.num_rows; ++r)
      worst =
          std::max(worst, vigil::test::row_value_by_math_md(spec, spec.rows[r], ws.solution.x[k]));
  return worst;
}

// No NaN in any number of the stats (costs may overflow to +inf only in
// absurd games; NaN never).
template <typename Stats>
bool stats_have_no_nan(const Stats& st) {
  if (std::isnan(st.max_violation) || std::isnan(st.merit)) return false;
  for (const auto c : st.cost)
    if (std::isnan(c)) return false;
  for (int i = 0; i < st.merit_count; ++i)
    if (std::isnan(st.merit_history[i])) return false;
  return true;
}

}  // namespace test
}  // namespace vigil::planner
