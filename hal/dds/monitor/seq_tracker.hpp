#pragma once
// Sequence numbers of one topic as a subscriber sees them: the publisher
// numbers each sample (+1), so a jump is samples lost on the way and a step
// back is a new publisher run.
#include <cstdint>

namespace vigil::monitor {

struct SeqTracker {
  bool started = false;
  std::uint32_t first = 0, last = 0;  // of the current publisher run
  std::uint64_t received = 0, lost = 0, gaps = 0, restarts = 0;

  // Samples missing just before this one (0 when contiguous).
  std::uint32_t see(std::uint32_t seq) {
    ++received;
    if (started && seq > last) {
      const std::uint32_t missing = seq - last - 1;
      if (missing > 0) {
        lost += missing;
        ++gaps;
      }
      last = seq;
      return missing;
    }
    if (started) ++restarts;
    started = true;
    first = last = seq;
    return 0;
  }
};

}  // namespace vigil::monitor
