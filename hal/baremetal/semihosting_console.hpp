#pragma once
// Console text through semihosting SYS_WRITE0, written as given (callers
// end their lines). Each call traps to the host: summaries, not the loop.
#include "hal/baremetal/semihosting.hpp"
#include "hal/console.hpp"

namespace vigil::hal::baremetal {

class SemihostingConsole final : public Console {
 public:
  void write(const char* text) override { semihosting::write0(text); }
};

}  // namespace vigil::hal::baremetal
