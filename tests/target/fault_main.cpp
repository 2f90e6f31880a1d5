// Faults on purpose, chosen by the command line (semihosting), so the tests
// can show the start-up code turns each into a line and exit code 99:
//   overflow   unbounded recursion runs the stack into the MPU guard
//   undefined  an undefined instruction (UsageFault)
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

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  if (std::strcmp(argv[1], "overflow") == 0) return recurse(0, 1 << 30);
  if (std::strcmp(argv[1], "undefined") == 0) asm volatile("udf #0");
  return 3;
}
