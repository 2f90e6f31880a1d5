#pragma once
// The status of a run that a fault or its watchdog ended, after a line
// starting "vigil: fault: ", on every target, so a supervisor (and ctest)
// tells such an end from a run's own result alike on each.
namespace vigil::hal {

constexpr int kFaultExitCode = 99;

}  // namespace vigil::hal
