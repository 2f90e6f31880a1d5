// Deliberately allocates, through malloc and operator new, so the tests can
// show each heap gate catches it (CMakeLists.txt next to this file).
#include <cstdlib>
#include <new>

// The linker script has no heap (no `end`), so newlib's own _sbrk would not
// link; this one refuses every request, enough to link the allocator in.
extern "C" void* _sbrk(int) { return reinterpret_cast<void*>(-1); }

int main() {
  // Volatile stores stop GCC from eliding the allocation pairs.
  void* volatile block = std::malloc(64);
  std::free(block);
  int* volatile number = new (std::nothrow) int(1);
  delete number;
  return 0;
}
