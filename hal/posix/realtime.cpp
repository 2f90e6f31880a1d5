#include "hal/posix/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace vigil::hal::posix {

std::string make_calling_thread_realtime(int priority) {
  if (priority < sched_get_priority_min(SCHED_FIFO) ||
      priority > sched_get_priority_max(SCHED_FIFO))
    return "SCHED_FIFO priority " + std::to_string(priority) + " is outside 1..99";
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    return std::string("mlockall failed: ") + std::strerror(errno);
  sched_param p{};
  p.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (rc != 0) return std::string("SCHED_FIFO refused: ") + std::strerror(rc);
  return {};
}

}  // namespace vigil::hal::posix
