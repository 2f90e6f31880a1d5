#pragma once
// Compile-time loop over player indices, so that per-player blocks keep
// fixed sizes (players may have different state and control dimensions).
#include <type_traits>
#include <utility>

namespace vigil::planner {

template <int I>
using Index = std::integral_constant<int, I>;

namespace detail {
template <typename F, int... Is>
constexpr void static_for_impl(F&& f, std::integer_sequence<int, Is...>) {
  (f(Index<Is>{}), ...);
}
}  // namespace detail

// Calls f(Index<0>{}), ..., f(Index<N-1>{}).
template <int N, typename F>
constexpr void static_for(F&& f) {
  detail::static_for_impl(f, std::make_integer_sequence<int, N>{});
}

}  // namespace vigil::planner
