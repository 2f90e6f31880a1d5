#pragma once
// The solver's heavy function templates for the built-in games, compiled once
// into the vigil_prebuilt library instead of in every translation unit that
// solves one of these games (each such unit spent ~12 s of -O3 on them).
//
// Optional: a unit that includes this header must link vigil::prebuilt; one
// that does not compiles the same templates itself, as before, and the
// planner stays header-only. Same code, same flags, so the same bits. The
// big kernels (quadraticise, the LQ Nash step) were out-of-line calls from
// IlqSolver before too; joint_step, the merit step and the row maxima were
// inlined into it and are calls now (vigil-solve's solve times: same within
// noise).
//
// Only free function templates are listed: IlqSolver's and PlannerLoop's
// members are defined in their classes, hence inline, and GCC instantiates
// inline functions in every unit even under `extern template`. They are the
// light part; what they call is here.
#include <array>

#include "planner/scenarios/intersection.hpp"
#include "planner/scenarios/merge.hpp"
#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"

// VIGIL_PREBUILT_KERNELS(extern, Spec) declares them, VIGIL_PREBUILT_KERNELS(, Spec)
// instantiates them (planner/prebuilt/*.cpp). A macro because an explicit
// instantiation cannot be written by a template. decltype(f<...>) is each
// function's own type, so a change of signature needs no edit here.
#define VIGIL_PREBUILT_KERNELS(EXTERN, ...)                                                    \
  EXTERN template decltype(joint_step<__VA_ARGS__>) joint_step<__VA_ARGS__>;                   \
  EXTERN template decltype(joint_linearisation<__VA_ARGS__>) joint_linearisation<__VA_ARGS__>; \
  EXTERN template decltype(quadraticise<__VA_ARGS__, prebuilt::Rows<__VA_ARGS__>>)             \
      quadraticise<__VA_ARGS__, prebuilt::Rows<__VA_ARGS__>>;                                  \
  EXTERN template decltype(lq_feedback_nash_step<typename __VA_ARGS__::P>)                     \
      lq_feedback_nash_step<typename __VA_ARGS__::P>;                                          \
  EXTERN template prebuilt::CoupledStep<typename __VA_ARGS__::P>                               \
      lq_coupled_step<typename __VA_ARGS__::P>;                                                \
  EXTERN template decltype(feedback_gradient_step<typename __VA_ARGS__::P>)                    \
      feedback_gradient_step<typename __VA_ARGS__::P>;                                         \
  EXTERN template decltype(max_violation<__VA_ARGS__, prebuilt::Rows<__VA_ARGS__>>)            \
      max_violation<__VA_ARGS__, prebuilt::Rows<__VA_ARGS__>>;                                 \
  EXTERN template decltype(update_multipliers<__VA_ARGS__, Workspace<__VA_ARGS__>>)            \
      update_multipliers<__VA_ARGS__, Workspace<__VA_ARGS__>>;                                 \
  EXTERN template decltype(shift_solution<__VA_ARGS__, Workspace<__VA_ARGS__>>)                \
      shift_solution<__VA_ARGS__, Workspace<__VA_ARGS__>>;                                     \
  EXTERN template decltype(strategy_is_finite<typename __VA_ARGS__::P>)                        \
      strategy_is_finite<typename __VA_ARGS__::P>;                                             \
  EXTERN template decltype(constraint_value<__VA_ARGS__>) constraint_value<__VA_ARGS__>;       \
  EXTERN template decltype(validate<__VA_ARGS__>) validate<__VA_ARGS__>

namespace vigil::planner {

namespace prebuilt {
// Per-row arrays as the solver passes them (multipliers, penalties, maxima).
template <typename Spec>
using Rows = std::array<typename Spec::Scalar, Spec::kMaxRows>;
// lq_coupled_step without the closed loop it can hand back (it has two
// overloads, so decltype cannot name one). The LQ unit test calls it.
template <typename P>
using CoupledStep = LqStepResult<P>(const LinearModel<P>&, const QuadraticModel<P>&,
                                    ValueFunctions<P>&, Gain<P>&,
                                    Eigen::Matrix<typename P::Scalar, P::m, 1>&);
}  // namespace prebuilt

// One line per game, for the games this build's library holds: CMake
// defines VIGIL_PREBUILT_<game> for each (planner/CMakeLists.txt). A unit
// that solves another game, or that does not link the library, compiles
// the templates itself.
#ifdef VIGIL_PREBUILT_oncoming_150
VIGIL_PREBUILT_KERNELS(extern, scenario::OncomingSpec<double, 150>);
#endif
#ifdef VIGIL_PREBUILT_oncoming_150_float
VIGIL_PREBUILT_KERNELS(extern, scenario::OncomingSpec<float, 150>);
#endif
#ifdef VIGIL_PREBUILT_oncoming_100
VIGIL_PREBUILT_KERNELS(extern, scenario::OncomingSpec<double, 100>);
#endif
#ifdef VIGIL_PREBUILT_intersection_150
VIGIL_PREBUILT_KERNELS(extern, scenario::IntersectionSpec<double, 150>);
#endif
#ifdef VIGIL_PREBUILT_intersection_100
VIGIL_PREBUILT_KERNELS(extern, scenario::IntersectionSpec<double, 100>);
#endif
#ifdef VIGIL_PREBUILT_merge_150
VIGIL_PREBUILT_KERNELS(extern, scenario::MergeSpec<double, 150>);
#endif
#ifdef VIGIL_PREBUILT_merge_100
VIGIL_PREBUILT_KERNELS(extern, scenario::MergeSpec<double, 100>);
#endif

}  // namespace vigil::planner
