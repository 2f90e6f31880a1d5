#pragma once
// The start-up code (toolchain/cortex-m7/startup.cpp) ends the run on every
// fault and unexpected exception, the NMI included, with one line and exit
// code 99 (semihosting::kFaultExitCode):
//   vigil: fault: <what> pc=0x<the stacked pc: where the code was>
// For a fault <what> names it and its status registers; for the NMI it is
// what a backend defines here (the CMSDK watchdog: "watchdog expired ...").

// What raised the NMI, or nullptr (the start-up code's weak default): the
// NMI is then reported like a fault.
extern "C" const char* vigil_nmi_reason() noexcept;
