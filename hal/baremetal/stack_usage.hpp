#pragma once
// Run-time stack measurement: the start-up code (toolchain/cortex-m7/
// startup.cpp) paints the whole stack at reset; the deepest word no longer
// holding the paint marks the worst use so far, across every call chain
// and interrupt that ran. Static .su frames cannot see call depth.
#include <cstddef>

// Bytes between the top of the stack and the deepest word ever written.
std::size_t vigil_stack_used_bytes();
// The linker script's stack size.
std::size_t vigil_stack_size_bytes();
