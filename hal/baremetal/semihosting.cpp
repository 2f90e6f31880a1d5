#include "hal/baremetal/semihosting.hpp"

#include <cstdint>

namespace vigil::hal::baremetal::semihosting {
namespace {

// Operation numbers and the exit reason of the Arm semihosting spec v2.
constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysGetCmdline = 0x15;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

std::uint32_t call(std::uint32_t operation, const void* argument) {
  register std::uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  // "memory": the host reads and writes the block r1 points to.
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void write0(const char* text) { call(kSysWrite0, text); }

void exit(int code) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(code)};
  call(kSysExitExtended, block);
  // A host that ignores the call leaves the image parked here, not
  // returning into whatever follows.
  for (;;) {
    asm volatile("wfi");
  }
}

int command_line(char* buffer, int capacity_bytes) {
  struct {
    char* buffer;
    int length;
  } block{buffer, capacity_bytes};
  if (call(kSysGetCmdline, &block) != 0) return -1;
  return block.length;
}

}  // namespace vigil::hal::baremetal::semihosting
