#pragma once
// Keeps the last command and a count; tests read them.
#include "hal/actuator.hpp"

namespace vigil::hal::fake {

class RecordingActuator final : public ActuatorSink {
 public:
  void write(const Command& command) override {
    last = command;
    ++count;
  }
  Command last{};
  unsigned count = 0;
};

}  // namespace vigil::hal::fake
