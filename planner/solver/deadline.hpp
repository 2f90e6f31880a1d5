#pragma once
// The caller's clock as the solver sees it. A deadline callable has
// expired(), polled before every iteration and line-search trial: true ends
// the solve with the best iterate so far. It may also have service(), which
// the solver calls every kServiceSteps steps of a backward sweep or a
// rollout and which never ends the solve: the caller's own periodic work
// (the firmware serves its command ticks there) then waits for a few steps
// of a solve, not a whole iteration (~13 ms on a Cortex-M7).
#include <type_traits>
#include <utility>

namespace vigil::planner {

struct NoDeadline {
  bool expired() const { return false; }
};

inline constexpr int kServiceSteps = 8;

// service() behind a plain function pointer, so the sweep and the rollout
// stay one function each whatever the deadline's type (as templates on it,
// the M7 image grew by 5.7 KB and its solves by 5 % more instructions).
struct ServiceHook {
  void (*call)(void*) = nullptr;
  void* context = nullptr;

  void at_step(int k) const {
    if (call && k % kServiceSteps == 0) call(context);
  }
};

template <typename D, typename = void>
struct HasService : std::false_type {};
template <typename D>
struct HasService<D, std::void_t<decltype(std::declval<D&>().service())>> : std::true_type {};

template <typename Deadline>
ServiceHook service_hook(Deadline& deadline) {
  if constexpr (HasService<Deadline>::value) {
    return {[](void* d) { static_cast<Deadline*>(d)->service(); },
            const_cast<void*>(static_cast<const void*>(&deadline))};
  } else {
    (void)deadline;
    return {};
  }
}

}  // namespace vigil::planner
