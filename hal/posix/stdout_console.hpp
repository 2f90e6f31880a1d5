#pragma once
#include <cstdio>

#include "hal/console.hpp"

namespace vigil::hal::posix {

class StdoutConsole final : public Console {
 public:
  void write(const char* text) override {
    std::fputs(text, stdout);
    std::fflush(stdout);
  }
};

}  // namespace vigil::hal::posix
