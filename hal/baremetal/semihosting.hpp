#pragma once
// Arm semihosting (BKPT 0xAB): text to, exit codes and the command line
// from the debugger or QEMU (-semihosting-config enable=on). Without a
// host attached the BKPT faults, so only images run under one may call it.
#include "hal/fault.hpp"

namespace vigil::hal::baremetal::semihosting {

// SYS_WRITE0: a NUL-terminated string, written as is.
void write0(const char* text);

// SYS_EXIT_EXTENDED: QEMU exits with `code` as its own status (the plain
// 32-bit SYS_EXIT can only say success or failure).
[[noreturn]] void exit(int code);

// The status of a run that a fault or the watchdog ended, after a line
// starting "vigil: fault: ": every target's (hal/fault.hpp).
constexpr int kFaultExitCode = hal::kFaultExitCode;

// SYS_GET_CMDLINE into `buffer` (NUL-terminated); the length, or -1 when
// the host has none or it does not fit.
int command_line(char* buffer, int capacity_bytes);

}  // namespace vigil::hal::baremetal::semihosting
