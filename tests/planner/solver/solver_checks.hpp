#pragma once
// Small helpers shared by the solver tests: readable gtest output for the
// status enums, and "is everything the caller reads finite".
#include <array>
#include <cmath>
#include <ostream>

#include "planner/core/status.hpp"
#include "planner/solver/constraint_state.hpp"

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
