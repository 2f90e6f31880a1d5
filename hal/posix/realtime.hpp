#pragma once
// Puts the calling thread where a planner loop belongs on Linux: memory
// locked (no page fault mid-cycle) and SCHED_FIFO above every normal thread,
// including the telemetry writer and the DDS stack, which keep the default
// policy. Needs CAP_SYS_NICE (root); the reason is returned when refused.
#include <string>

namespace vigil::hal::posix {

// priority: 1..99 (SCHED_FIFO). Empty string on success.
std::string make_calling_thread_realtime(int priority);

}  // namespace vigil::hal::posix
