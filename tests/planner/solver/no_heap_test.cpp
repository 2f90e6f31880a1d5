// A solve allocates nothing (style.md: one Workspace, no malloc inside a
// solve). Every allocation entry point of this executable is replaced by a
// counting one; the counters are armed only around the solver call, and
// Eigen's own run-time switch (EIGEN_RUNTIME_NO_MALLOC) is off there too.
//
// Eigen: the planner's interface defines EIGEN_NO_MALLOC, which Eigen checks
// before EIGEN_RUNTIME_NO_MALLOC and which hides set_is_malloc_allowed(). This
// TU replaces it with the run-time switch (CMake defines
// EIGEN_RUNTIME_NO_MALLOC for this target). Both only act through
// eigen_assert, i.e. in builds without NDEBUG (host-debug); in Release the
// counters below are the check.
#ifdef EIGEN_NO_MALLOC
#undef EIGEN_NO_MALLOC
#endif
#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "the no-heap test needs EIGEN_RUNTIME_NO_MALLOC (set by tests/solver/CMakeLists.txt)"
#endif

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include "planner/scenarios/oncoming.hpp"
#include "planner/solver/ilq_solver.hpp"
#include "planner/solver/warm_start.hpp"
#include "solver_checks.hpp"

// --- Counting allocation hooks ------------------------------------------------
namespace {
struct Counters {
  long news = 0;     // operator new / new[] (any overload)
  long deletes = 0;  // operator delete / delete[] of a non-null pointer
  long mallocs = 0;  // malloc, calloc, realloc, aligned variants
  long frees = 0;    // free of a non-null pointer
};
bool g_armed = false;
Counters g_count;
void* volatile g_sink = nullptr;  // keeps deliberate allocations from being elided

void* counted_new(std::size_t n) {
  if (g_armed) ++g_count.news;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_new_aligned(std::size_t n, std::align_val_t a) {
  if (g_armed) ++g_count.news;
  const std::size_t al = static_cast<std::size_t>(a);
  void* p = nullptr;
  if (posix_memalign(&p, al < sizeof(void*) ? sizeof(void*) : al, n == 0 ? 1 : n) == 0) return p;
  throw std::bad_alloc();
}
void counted_delete(void* p) noexcept {
  if (!p) return;
  if (g_armed) ++g_count.deletes;
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return counted_new_aligned(n, a);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return counted_new_aligned(n, a);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  counted_delete(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  counted_delete(p);
}

// The C allocator: glibc exports its implementation as __libc_*, so a
// definition of malloc & co. here interposes every call in the process
// (libstdc++ and libc included) and forwards to the real one. Under
// AddressSanitizer the sanitizer owns malloc, and a second definition would
// bypass its shadow memory; there only operator new (above) is counted, and
// the Eigen run-time switch plus ASan's own bookkeeping stand for the rest.
#ifndef __SANITIZE_ADDRESS__
#define VIGIL_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t) noexcept;
void* __libc_calloc(std::size_t, std::size_t) noexcept;
void* __libc_realloc(void*, std::size_t) noexcept;
void* __libc_memalign(std::size_t, std::size_t) noexcept;
void __libc_free(void*) noexcept;

void* malloc(std::size_t n) noexcept {
  if (g_armed) ++g_count.mallocs;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  if (g_armed) ++g_count.mallocs;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) noexcept {
  if (g_armed) ++g_count.mallocs;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t al, std::size_t n) noexcept {
  if (g_armed) ++g_count.mallocs;
  return __libc_memalign(al, n);
}
void* aligned_alloc(std::size_t al, std::size_t n) noexcept {
  if (g_armed) ++g_count.mallocs;
  return __libc_memalign(al, n);
}
int posix_memalign(void** out, std::size_t al, std::size_t n) noexcept {
  if (g_armed) ++g_count.mallocs;
  void* p = __libc_memalign(al, n);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* p) noexcept {
  if (p && g_armed) ++g_count.frees;
  __libc_free(p);
}
}  // extern "C"
#else
#define VIGIL_COUNT_MALLOC 0
#endif

namespace vigil::planner {
namespace {

using Spec = scenario::OncomingSpec<double, 150>;
using Solver = IlqSolver<Spec>;

// Arms the counters and Eigen's switch for the lifetime of the object.
struct NoHeapRegion {
  NoHeapRegion() {
    g_count = Counters{};
    Eigen::internal::set_is_malloc_allowed(false);
    g_armed = true;
  }
  ~NoHeapRegion() { disarm(); }
  Counters disarm() {
    g_armed = false;
    Eigen::internal::set_is_malloc_allowed(true);
    return g_count;
  }
};

void expect_none(const Counters& c) {
  EXPECT_EQ(c.news, 0);
  EXPECT_EQ(c.deletes, 0);
  EXPECT_EQ(c.mallocs, 0);
  EXPECT_EQ(c.frees, 0);
}

// Expires on its n-th poll: the solver's deadline path (best-iterate copy).
struct PollDeadline {
  int remaining;
  bool expired() { return --remaining < 0; }
};

Solver::WS& workspace() {
  static Solver::WS ws;
  return ws;
}

TEST(NoHeap, HookCountsDeliberateAllocations) {
  NoHeapRegion region;
  int* p = new int(7);
  g_sink = p;
  delete p;
  {
    std::vector<int> v(10);
    g_sink = v.data();
  }
  void* m = std::malloc(16);
  g_sink = m;
  std::free(m);
  const Counters c = region.disarm();
  EXPECT_EQ(c.news, 2);  // new int, the vector's buffer
  EXPECT_EQ(c.deletes, 2);
  // operator new forwards to malloc, so malloc sees those two plus its own.
  EXPECT_EQ(c.mallocs, VIGIL_COUNT_MALLOC ? 3 : 0);
  EXPECT_EQ(c.frees, VIGIL_COUNT_MALLOC ? 3 : 0);
  g_count = Counters{};
}

TEST(NoHeap, ColdSolveAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(0);
  const SolverOptions<double> opt;
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_EQ(st.status, SolveStatus::converged);
  EXPECT_GT(st.iterations, 1);
}

// A solve that ends short of success returns the least-violating iterate
// (a copy in finish): T_adv = 2.5 s, the hard case, with a budget of a few
// iterations, which also keeps the sanitizer build quick.
TEST(NoHeap, UnfinishedSolveAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(steps_before(2.5, 0.1));
  SolverOptions<double> opt;
  opt.max_iterations = 4;
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_NE(st.status, SolveStatus::converged);
}

// Receding horizon (math.md §7): shift_solution (absolute anchor, so
// shift_windows runs too) and three warm resolves. The benign game keeps the
// sanitizer build quick; receding_horizon_test covers the window motion.
TEST(NoHeap, ShiftAndWarmResolveAllocateNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(0);
  spec.anchor = WindowAnchor::absolute;
  const SolverOptions<double> opt;
  Solver::solve(spec, ws, opt);
  NoHeapRegion region;
  for (int r = 0; r < 3; ++r) {
    spec.x0 = ws.solution.x[1];
    shift_solution(spec, ws, 1);
    Solver::resolve(spec, ws, opt);
  }
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_TRUE(ws.stats.warm_started);
  EXPECT_GT(ws.stats.iterations, 0);
}

TEST(NoHeap, SolveWithDeadlineAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(0);
  const SolverOptions<double> opt;
  PollDeadline deadline{20};
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt, deadline);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_EQ(st.status, SolveStatus::deadline);
}

TEST(NoHeap, RejectedInputAllocatesNothing) {
  auto& ws = workspace();
  static Spec spec = scenario::oncoming<double, 150>(-1);
  const SolverOptions<double> opt;
  NoHeapRegion region;
  const auto& st = Solver::solve(spec, ws, opt);
  const Counters c = region.disarm();
  expect_none(c);
  EXPECT_EQ(st.status, SolveStatus::invalid_input);
}

}  // namespace
}  // namespace vigil::planner
