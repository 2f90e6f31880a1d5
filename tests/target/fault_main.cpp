// Faults on purpose, chosen by the command line (semihosting), so the tests
// can show the start-up code turns each into a line and exit code 99:
//   overflow   unbounded recursion runs the stack into the MPU guard
//   undefined  an undefined instruction (UsageFault)
//   process-stack  the same, in undefined_on_process_stack() with the
//                  thread on the process stack (PSP): the reported pc must
//                  come from the frame pushed there, not from the main stack
#include <cstdint>
#include <cstring>

namespace {

// The volatile frame and the run-time limit keep GCC from turning the
// recursion into a loop or flagging it as infinite.
int recurse(int depth, int limit) {
  volatile char frame[200];
  frame[0] = char(depth);
  if (depth == limit) return frame[0];
  return recurse(depth + 1, limit) + frame[0];
}

}  // namespace

// A C name and never inlined, so the test finds its address range with nm
// (tests/support/pc_in_function.sh).
extern "C" [[noreturn, gnu::noinline]] void undefined_on_process_stack() {
  alignas(8) static std::uint32_t process_stack[64];
  asm volatile(
      "msr psp, %0\n"
      "mrs r0, control\n"
      "orr r0, r0, #2\n"  // SPSEL: thread mode runs on PSP
      "msr control, r0\n"
      "isb\n"
      "udf #1\n"
      :
      : "r"(process_stack + 64)
      : "r0", "memory");
  __builtin_unreachable();
}

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  if (std::strcmp(argv[1], "overflow") == 0) return recurse(0, 1 << 30);
  if (std::strcmp(argv[1], "undefined") == 0) asm volatile("udf #0");
  if (std::strcmp(argv[1], "process-stack") == 0) undefined_on_process_stack();
  return 3;
}
