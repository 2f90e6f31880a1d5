#pragma once
// Lock-free single-producer single-consumer ring: the planner loop pushes
// telemetry frames by value, the DDS writer thread pops them. Neither side
// ever waits on the other. A full ring refuses the newest frame (push
// returns false) so the producer, which counts refusals, sees every drop;
// dropping the oldest instead would need the producer to touch the
// consumer's index.
#include <atomic>
#include <cstddef>

namespace vigil::hal::dds {

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "a power of two");
  static_assert(std::atomic<std::size_t>::is_always_lock_free, "the loop must never take a lock");

 public:
  static constexpr std::size_t capacity() { return Capacity; }

  // Producer only. False when full: the frame is dropped.
  bool try_push(const T& item) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) return false;
    slots_[head & (Capacity - 1)] = item;
    head_.store(head + 1, std::memory_order_release);  // publishes the slot
    return true;
  }

  // Consumer only. False when empty.
  bool try_pop(T& out) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    out = slots_[tail & (Capacity - 1)];
    tail_.store(tail + 1, std::memory_order_release);  // frees the slot
    return true;
  }

  // Either side; exact only when the other side is idle.
  std::size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }

 private:
  // Separate cache lines: each index is written by one thread only.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  alignas(64) T slots_[Capacity]{};
};

}  // namespace vigil::hal::dds
