#pragma once
// Heap-use counters for tests that prove "no allocation" (architecture.md).
// counting_allocator.cpp replaces operator new/delete and, outside
// AddressSanitizer builds (where ASan owns malloc), malloc and free too.
#ifdef EIGEN_NO_MALLOC
#undef EIGEN_NO_MALLOC
#endif
#include <Eigen/Core>

namespace vigil::test {

struct AllocationCounts {
  long news = 0;     // operator new / new[] (any overload)
  long deletes = 0;  // operator delete / delete[] of a non-null pointer
  long mallocs = 0;  // malloc, calloc, realloc, aligned variants
  long frees = 0;    // free of a non-null pointer
  long total() const { return news + deletes + mallocs + frees; }
};

#ifdef __SANITIZE_ADDRESS__
inline constexpr bool kCountsMalloc = false;
#else
inline constexpr bool kCountsMalloc = true;
#endif

// Armed on this thread only (initial-exec TLS of the executable: reading it
// inside malloc allocates nothing).
extern thread_local bool g_armed;
extern AllocationCounts g_count;
extern void* volatile g_sink;  // keeps deliberate allocations from being elided

// Arms the counters on the calling thread, and Eigen's run-time switch when
// the TU has it, for the lifetime of the object.
struct NoHeapRegion {
  NoHeapRegion() {
    g_count = AllocationCounts{};
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(false);
#endif
    g_armed = true;
  }
  ~NoHeapRegion() { disarm(); }
  AllocationCounts disarm() {
    g_armed = false;
#ifdef EIGEN_RUNTIME_NO_MALLOC
    Eigen::internal::set_is_malloc_allowed(true);
#endif
    return g_count;
  }
};

}  // namespace vigil::test
